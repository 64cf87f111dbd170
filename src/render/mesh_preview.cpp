#include "render/mesh_preview.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <system_error>
#include <thread>

#include "core/error.h"
#include "deform/deformer.h"
#include "render/frame_list.h"

namespace fcd {

namespace {

constexpr double kFill = 0.9;  // of a cell the fitted frames span at most
constexpr double kAmbient = 0.3;
constexpr Rgb kRestGrey{0.55, 0.55, 0.55};
constexpr Rgb kInk{0.15, 0.15, 0.17};

// A position in view space (right, up, toward the viewer), as floats: it only feeds pixels.
struct ViewPoint {
  float x, y, z;
};
using ViewPositions = std::vector<ViewPoint>;

// Throws fcd::Error (DataInvalid) naming |what| when a position does not fit a float, which
// only a runaway deformation produces.
ViewPositions project(std::span<const Vec3> positions, const ViewBasis& basis,
                      const std::string& what) {
  ViewPositions v(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const Vec3 q = basis.apply(positions[i]);
    v[i] = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)};
    if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y) || !std::isfinite(v[i].z))
      fail(ErrorKind::DataInvalid, "",
           what + ": the mesh reaches coordinates too large to draw (beyond 3e38)");
  }
  return v;
}

// Runs job(i) for every i in [0, n) on up to one thread per core (at most 8), each taking the
// next i as it finishes: frames and cells are independent of each other.
template <typename Job>
void inParallel(size_t n, const Job& job) {
  const size_t threads = std::clamp<size_t>(std::thread::hardware_concurrency(), 1, 8);
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(std::min(threads, n));
  const auto work = [&](size_t slot) {
    try {
      for (size_t i = next++; i < n; i = next++) job(i);
    } catch (...) {
      errors[slot] = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < errors.size(); ++t) {
    try {
      pool.emplace_back(work, t);
    } catch (const std::system_error&) {
      break;  // no more threads: the running ones take the remaining jobs
    }
  }
  if (!errors.empty()) work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

// The rest pose first, then each frame, evaluated by the kernel `deform` uses.
std::vector<ViewPositions> evaluateFrames(const Animation& anim, const Mesh& rest,
                                          const std::vector<int>& frames, const ViewBasis& basis,
                                          Diagnostics& diag) {
  const Deformer deformer(anim, rest.positions, DeformerOptions{}, diag);
  std::vector<ViewPositions> out(frames.size() + 1);
  inParallel(out.size(), [&](size_t i) {
    if (i == 0) {
      out[0] = project(rest.positions, basis, "the rest pose");
      return;
    }
    std::vector<Vec3> positions(rest.positions.size());
    deformer.evaluate(frames[i - 1], positions, {});
    out[i] = project(positions, basis, "frame " + std::to_string(frames[i - 1]));
  });
  return out;
}

std::vector<PreviewCell> layoutCells(const std::vector<int>& frames, int& width, int& height) {
  const int n = static_cast<int>(frames.size());
  const int cols = n <= 6 ? n : static_cast<int>(std::ceil(std::sqrt(1.5 * n)));
  const int rows = (n + cols - 1) / cols;
  if (width == 0) width = cols * kPreviewCellSize;
  if (height == 0) height = rows * kPreviewCellSize;
  const double cell_w = std::floor(static_cast<double>(width) / cols);
  const double cell_h = std::floor(static_cast<double>(height) / rows);
  if (cell_w < 16 || cell_h < kPreviewLabelHeight + 16)
    fail(ErrorKind::Usage, "--size",
         "too small for " + std::to_string(n) + " cells (at least " + std::to_string(cols * 16) +
             "x" + std::to_string(rows * static_cast<int>(kPreviewLabelHeight + 16)) + ")");
  std::vector<PreviewCell> cells;
  for (int i = 0; i < n; ++i)
    cells.push_back({frames[static_cast<size_t>(i)], (i % cols) * cell_w, (i / cols) * cell_h,
                     cell_w, cell_h - kPreviewLabelHeight});
  return cells;
}

// The same scale and centre for every cell: the union of all the frames' extents fits.
void fitView(const std::vector<ViewPositions>& frames, PreviewLayout& layout) {
  float lo_x = std::numeric_limits<float>::max(), lo_y = lo_x;
  float hi_x = -lo_x, hi_y = -lo_x;
  for (const ViewPositions& f : frames) {
    for (const ViewPoint& p : f) {
      lo_x = std::min(lo_x, p.x);
      hi_x = std::max(hi_x, p.x);
      lo_y = std::min(lo_y, p.y);
      hi_y = std::max(hi_y, p.y);
    }
  }
  layout.center = {0.5 * (static_cast<double>(lo_x) + hi_x),
                   0.5 * (static_cast<double>(lo_y) + hi_y)};
  const PreviewCell& c = layout.cells.front();
  const double sx = hi_x > lo_x ? kFill * c.w / (static_cast<double>(hi_x) - lo_x) : 0;
  const double sy = hi_y > lo_y ? kFill * c.h / (static_cast<double>(hi_y) - lo_y) : 0;
  layout.scale = sx > 0 && sy > 0 ? std::min(sx, sy) : std::max({sx, sy, 1.0});
}

struct FaceOrder {
  float depth;
  float shade;
  std::uint32_t first;  // into CellFaces::corners
  std::uint32_t count;
};

struct PixelPoint {
  float x, y;
};

// The faces one cell paints, back to front, with their corners already in pixels (so that
// painting, in depth order, reads each face from one place rather than chasing indices).
struct CellFaces {
  std::vector<PixelPoint> corners;
  std::vector<FaceOrder> order;
};

// Whether [lo, hi] holds a pixel centre (k + 0.5). Without antialiasing cairo paints exactly
// the pixels whose centres a shape covers, so a face that spans no centre on some axis paints
// nothing: with 1M faces most are such specks, and skipping them saves most of the work.
constexpr float kSlack = 0.25f;
bool spansPixelCentre(float lo, float hi) {
  return std::floor(hi - 0.5f + kSlack) >= std::ceil(lo - 0.5f - kSlack);
}

// A face's normal comes from Newell's method (so polygons need no triangulation) and is
// turned towards the viewer, so open meshes show their insides lit.
CellFaces sortFaces(const Mesh& mesh, const ViewPositions& v, const PreviewLayout& l,
                    const PreviewCell& cell) {
  static const Vec3 light = [] {
    const Vec3 d{-0.35, 0.55, 0.75};
    return (1 / length(d)) * d;
  }();
  const double cx = cell.w / 2, cy = cell.h / 2;
  CellFaces out;
  out.order.reserve(mesh.faceCount());
  out.corners.reserve(mesh.corners.size());
  for (std::uint32_t f = 0; f < mesh.faceCount(); ++f) {
    const std::uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
    Vec3 n{};
    double depth = 0;
    float lo_x = std::numeric_limits<float>::max(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
    const auto first = static_cast<std::uint32_t>(out.corners.size());
    for (std::uint32_t c = b; c < e; ++c) {
      const ViewPoint& p = v[static_cast<size_t>(mesh.corners[c].v)];
      const ViewPoint& q = v[static_cast<size_t>(mesh.corners[c + 1 < e ? c + 1 : b].v)];
      n.x += (static_cast<double>(p.y) - q.y) * (static_cast<double>(p.z) + q.z);
      n.y += (static_cast<double>(p.z) - q.z) * (static_cast<double>(p.x) + q.x);
      n.z += (static_cast<double>(p.x) - q.x) * (static_cast<double>(p.y) + q.y);
      depth += p.z;
      const PixelPoint px{static_cast<float>(cx + (p.x - l.center.x) * l.scale),
                          static_cast<float>(cy - (p.y - l.center.y) * l.scale)};
      lo_x = std::min(lo_x, px.x);
      hi_x = std::max(hi_x, px.x);
      lo_y = std::min(lo_y, px.y);
      hi_y = std::max(hi_y, px.y);
      out.corners.push_back(px);
    }
    const double len = length(n);
    if (!(len > 0) || !spansPixelCentre(lo_x, hi_x) || !spansPixelCentre(lo_y, hi_y)) {
      out.corners.resize(first);  // paints nothing
      continue;
    }
    const double lit = std::abs(dot(n, light)) / len;
    out.order.push_back({static_cast<float>(depth / (e - b)),
                         static_cast<float>(kAmbient + (1 - kAmbient) * lit), first, e - b});
  }
  // Ties go in face order, so that the picture does not depend on the sort's whims.
  std::sort(out.order.begin(), out.order.end(), [](const FaceOrder& a, const FaceOrder& b) {
    return a.depth < b.depth || (a.depth == b.depth && a.first < b.first);
  });
  return out;
}

// Paints |v|'s faces on |cr|, whose origin is the cell's top left.
void drawFaces(cairo_t* cr, const Mesh& mesh, const ViewPositions& v, const PreviewLayout& l,
               const PreviewCell& cell, Rgb base) {
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);  // no seams between neighbouring faces
  const CellFaces faces = sortFaces(mesh, v, l, cell);
  for (const FaceOrder& o : faces.order) {
    const PixelPoint* p = &faces.corners[o.first];
    cairo_move_to(cr, p[0].x, p[0].y);
    for (std::uint32_t c = 1; c < o.count; ++c) cairo_line_to(cr, p[c].x, p[c].y);
    cairo_set_source_rgb(cr, base.r * o.shade, base.g * o.shade, base.b * o.shade);
    cairo_fill(cr);
  }
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

SurfacePtr newCellSurface(const PreviewCell& cell) {
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(cell.w),
                                          static_cast<int>(cell.h)),
               &cairo_surface_destroy);
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
    fail(ErrorKind::IoError, "",
         std::string("cannot create a preview cell: ") +
             cairo_status_to_string(cairo_surface_status(s.get())));
  return s;
}

// One cell's picture: the rest pose faint behind the first cell, then the frame.
SurfacePtr renderCell(const Mesh& mesh, const std::vector<ViewPositions>& frames,
                      const PreviewLayout& layout, size_t index) {
  const PreviewCell& cell = layout.cells[index];
  SurfacePtr surface = newCellSurface(cell);
  const ContextPtr cr(cairo_create(surface.get()), &cairo_destroy);
  if (index == 0) {
    SurfacePtr rest = newCellSurface(cell);
    drawFaces(ContextPtr(cairo_create(rest.get()), &cairo_destroy).get(), mesh, frames[0], layout,
              cell, kRestGrey);
    cairo_set_source_surface(cr.get(), rest.get(), 0, 0);
    cairo_paint_with_alpha(cr.get(), kPreviewRestAlpha);
  }
  drawFaces(cr.get(), mesh, frames[index + 1], layout, cell, kPreviewSurface);
  cairo_surface_flush(surface.get());
  return surface;
}

// Each cell is drawn on its own surface.
std::vector<SurfacePtr> renderCells(const Mesh& mesh, const std::vector<ViewPositions>& frames,
                                    const PreviewLayout& layout) {
  const size_t n = layout.cells.size();
  std::vector<SurfacePtr> out;
  for (size_t i = 0; i < n; ++i) out.emplace_back(nullptr, &cairo_surface_destroy);
  inParallel(n, [&](size_t i) { out[i] = renderCell(mesh, frames, layout, i); });
  return out;
}

void drawLabels(cairo_t* cr, const PreviewLayout& layout) {
  useFont(cr, 15);
  setColor(cr, kInk);
  for (size_t i = 0; i < layout.cells.size(); ++i) {
    const PreviewCell& c = layout.cells[i];
    std::string text = "frame " + std::to_string(c.frame);
    if (i == 0) text += "   (grey: rest pose)";
    drawText(cr, c.x + c.w / 2, c.y + c.h + kPreviewLabelHeight / 2, text, 0.5, 0.5);
  }
}

}  // namespace

Vec2 PreviewLayout::toPixel(size_t cell, Vec3 p) const {
  const Vec3 q = basis.apply(p);
  const PreviewCell& c = cells[cell];
  return {c.x + c.w / 2 + (q.x - center.x) * scale, c.y + c.h / 2 - (q.y - center.y) * scale};
}

std::string renderPreview(const Animation& anim, const Mesh& rest, const PreviewOptions& options,
                          PictureFormat format, Diagnostics& diag, PreviewLayout* layout_out) {
  PreviewLayout layout;
  const std::vector<int> frames =
      options.frames.empty() ? spreadFrames(anim.frames, kPreviewDefaultFrames) : options.frames;
  if (frames.size() > kMaxPreviewFrames)
    fail(ErrorKind::Usage, "--frames",
         "more than " + std::to_string(kMaxPreviewFrames) + " frames in one preview");
  layout.width = options.width;
  layout.height = options.height;
  layout.cells = layoutCells(frames, layout.width, layout.height);
  layout.basis = viewBasis(options.view);
  const std::vector<ViewPositions> views = evaluateFrames(anim, rest, frames, layout.basis, diag);
  fitView(views, layout);
  const std::vector<SurfacePtr> cells = renderCells(rest, views, layout);
  std::string bytes = renderPicture(format, layout.width, layout.height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t i = 0; i < cells.size(); ++i) {
      cairo_set_source_surface(cr, cells[i].get(), layout.cells[i].x, layout.cells[i].y);
      cairo_paint(cr);
    }
    drawLabels(cr, layout);
  });
  if (layout_out) *layout_out = layout;
  return bytes;
}

}  // namespace fcd
