#include "render/mesh_preview.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <system_error>
#include <thread>

#include "core/error.h"
#include "deform/deformer.h"
#include "deform/domain.h"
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

// Runs job(i) for every i in [0, n) on |thread_count| threads (0: one per core, at most 8),
// each taking the next i as it finishes: frames and cells are independent of each other, and
// every job writes only its own slot, so the result does not depend on the count.
template <typename Job>
void inParallel(size_t n, int thread_count, const Job& job) {
  const size_t threads = thread_count > 0
                             ? static_cast<size_t>(thread_count)
                             : std::clamp<size_t>(std::thread::hardware_concurrency(), 1, 8);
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

// A deformer's domain box, pivot and flat axes, mapped from its local space to the world.
PreviewLayout::Domain worldDomain(const Stage& stage, const DomainMap& map) {
  PreviewLayout::Domain d;
  const Space& space = stage.spec->space;
  for (int k = 0; k < 8; ++k) {
    Vec3 local = map.origin;
    for (int a = 0; a < 3; ++a)
      if (k & (1 << a)) local[a] += map.extent[a];
    d.corners[static_cast<size_t>(k)] = space.toWorld(local);
  }
  d.pivot = space.toWorld(map.pivot);
  for (int a = 0; a < 3; ++a) d.flat[a] = !(map.extent[a] > 0);
  return d;
}

std::vector<PreviewLayout::Domain> worldDomains(const Deformer& deformer, double frame) {
  std::vector<PreviewLayout::Domain> out;
  const std::vector<DomainMap> maps = deformer.domainMaps(frame);
  for (std::size_t k = 0; k < maps.size(); ++k)
    out.push_back(worldDomain(deformer.stages()[k], maps[k]));
  return out;
}

// The rest pose first, then each frame, evaluated by the kernel `deform` uses.
// |domains| receives each deformer's domain in world coordinates (at the first frame shown, for
// a deformer that measures its input).
std::vector<ViewPositions> evaluateFrames(const Animation& anim, const Mesh& rest,
                                          const std::vector<double>& frames, const ViewBasis& basis,
                                          int threads, Diagnostics& diag,
                                          std::vector<PreviewLayout::Domain>& domains) {
  const Deformer deformer(anim, rest.positions, DeformerOptions{}, diag);
  domains = worldDomains(deformer, frames.empty() ? anim.frames.start : frames.front());
  std::vector<ViewPositions> out(frames.size() + 1);
  inParallel(out.size(), threads, [&](size_t i) {
    if (i == 0) {
      out[0] = project(rest.positions, basis, "the rest pose");
      return;
    }
    std::vector<Vec3> positions(rest.positions.size());
    deformer.evaluate(frames[i - 1], positions, {});
    out[i] = project(positions, basis, "frame " + frameText(frames[i - 1]));
  });
  return out;
}

std::vector<PreviewCell> layoutCells(const std::vector<double>& frames, int& width, int& height) {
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
                                    const PreviewLayout& layout, int threads) {
  const size_t n = layout.cells.size();
  std::vector<SurfacePtr> out;
  for (size_t i = 0; i < n; ++i) out.emplace_back(nullptr, &cairo_surface_destroy);
  inParallel(n, threads, [&](size_t i) { out[i] = renderCell(mesh, frames, layout, i); });
  return out;
}

void drawLabels(cairo_t* cr, const PreviewLayout& layout) {
  setColor(cr, kInk);
  for (const PreviewLabel& l : layout.labels) {
    useFont(cr, l.size);
    drawText(cr, l.box.x, l.box.y, l.text, 0, 0);
  }
}

// The 8 corners of the box [lo, hi], corner k taking hi on axis a when bit a of k is set.
// A label at |p| (its centre), kept inside |area|, in the current colour with a white halo so
// that it reads over the mesh.
void drawLabelInside(cairo_t* cr, Vec2 p, const std::string& text, const Rect& area) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double x = std::clamp(p.x - e.width / 2, area.x + 2, area.right() - 2 - e.width);
  const double y = std::clamp(p.y - e.height / 2, area.y + 2, area.bottom() - 2 - e.height);
  cairo_pattern_t* color = cairo_pattern_reference(cairo_get_source(cr));
  cairo_move_to(cr, x - e.x_bearing, y - e.y_bearing);
  cairo_text_path(cr, text.c_str());
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 3);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke_preserve(cr);
  cairo_set_source(cr, color);
  cairo_fill(cr);
  cairo_pattern_destroy(color);
}

// A deformer's domain box, the axes u, v, w from its minimum corner and the pivot, over each
// cell; |deformer_label| names the pivot when there are several deformers.
void drawDomain(cairo_t* cr, const PreviewLayout& layout, const PreviewLayout::Domain& domain,
                const std::string& deformer_label) {
  const std::array<Vec3, 8>& corners = domain.corners;
  for (size_t i = 0; i < layout.cells.size(); ++i) {
    const PreviewCell& c = layout.cells[i];
    const Rect area{c.x, c.y, c.w, c.h};
    cairo_save(cr);
    cairo_rectangle(cr, c.x, c.y, c.w, c.h);
    cairo_clip(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
    // The box: the 12 edges joining corners that differ on one axis.
    setColor(cr, kDomainBoxColor);
    cairo_set_line_width(cr, 2);
    for (int k = 0; k < 8; ++k) {
      for (int a = 0; a < 3; ++a) {
        if (k & (1 << a)) continue;
        const Vec2 p = layout.toPixel(i, corners[static_cast<size_t>(k)]);
        const Vec2 q = layout.toPixel(i, corners[static_cast<size_t>(k | (1 << a))]);
        cairo_move_to(cr, p.x, p.y);
        cairo_line_to(cr, q.x, q.y);
      }
    }
    cairo_stroke(cr);
    // The axes: from the minimum corner (u = v = w = 0) along each box edge to coordinate 1.
    const Vec2 o = layout.toPixel(i, corners[0]);
    useFont(cr, 13, true);
    for (int a = 0; a < 3; ++a) {
      if (domain.flat[a]) continue;
      const Vec3 end = corners[static_cast<size_t>(1 << a)];
      const Vec2 q = layout.toPixel(i, end);
      const double dx = q.x - o.x, dy = q.y - o.y, len = std::hypot(dx, dy);
      const std::string name(1, "uvw"[a]);
      setColor(cr, kDomainAxisColor[a]);
      if (len < 6) {
        // The axis points along the line of sight: a dot (toward the viewer) or a cross.
        const bool toward = dot(end - corners[0], layout.basis.toward) > 0;
        cairo_set_line_width(cr, 1.5);
        cairo_arc(cr, o.x, o.y, 6, 0, 2 * std::numbers::pi);
        cairo_stroke(cr);
        if (toward) {
          cairo_arc(cr, o.x, o.y, 2, 0, 2 * std::numbers::pi);
          cairo_fill(cr);
        } else {
          cairo_move_to(cr, o.x - 4, o.y - 4);
          cairo_line_to(cr, o.x + 4, o.y + 4);
          cairo_move_to(cr, o.x + 4, o.y - 4);
          cairo_line_to(cr, o.x - 4, o.y + 4);
          cairo_stroke(cr);
        }
        // Said in words where there is room; the dot or cross alone in a narrow cell.
        std::string label = name + (toward ? " (toward you)" : " (away)");
        cairo_text_extents_t e;
        cairo_text_extents(cr, label.c_str(), &e);
        if (e.width > 0.4 * c.w) label = name;
        drawLabelInside(cr, {o.x - 14, o.y + 14}, label, area);
        continue;
      }
      const double ux = dx / len, uy = dy / len;
      cairo_set_line_width(cr, 3);
      cairo_move_to(cr, o.x, o.y);
      cairo_line_to(cr, q.x, q.y);
      cairo_stroke(cr);
      // The arrowhead at coordinate 1.
      cairo_move_to(cr, q.x + 9 * ux, q.y + 9 * uy);
      cairo_line_to(cr, q.x - 3 * ux + 5 * uy, q.y - 3 * uy - 5 * ux);
      cairo_line_to(cr, q.x - 3 * ux - 5 * uy, q.y - 3 * uy + 5 * ux);
      cairo_close_path(cr);
      cairo_fill(cr);
      drawLabelInside(cr, {q.x + 20 * ux, q.y + 20 * uy}, name, area);
    }
    // The pivot: a ringed dot.
    const Vec2 pv = layout.toPixel(i, domain.pivot);
    cairo_arc(cr, pv.x, pv.y, 5, 0, 2 * std::numbers::pi);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    setColor(cr, kDomainBoxColor);
    cairo_set_line_width(cr, 2);
    cairo_stroke(cr);
    cairo_arc(cr, pv.x, pv.y, 2, 0, 2 * std::numbers::pi);
    cairo_fill(cr);
    useFont(cr, 11);
    setColor(cr, kInk);
    drawLabelInside(cr, {pv.x + 26, pv.y - 10},
                    deformer_label.empty() ? "pivot" : "pivot " + deformer_label, area);
    cairo_restore(cr);
  }
}

}  // namespace

std::vector<PreviewLabel> layoutPreviewLabels(const std::vector<PreviewCell>& cells) {
  const TextMeasure m;
  std::vector<PreviewLabel> out;
  for (size_t i = 0; i < cells.size(); ++i) {
    const PreviewCell& c = cells[i];
    const Rect bounds = c.bounds();
    const double room = c.w - 8;
    const std::string plain = "frame " + frameText(c.frame);
    std::vector<std::string> texts;
    if (i == 0) texts.push_back(plain + "   (grey: rest pose)");
    texts.push_back(plain);
    PreviewLabel l;
    l.text.clear();
    // The longest text at the largest size that fits; else the plain text shortened.
    for (const std::string& t : texts) {
      for (double size = kPreviewLabelFont; size >= kPreviewLabelMinFont && l.text.empty();
           size -= 1) {
        if (m.width(t, size) <= room) {
          l.text = t;
          l.size = size;
        }
      }
      if (!l.text.empty()) break;
    }
    if (l.text.empty()) {
      l.size = kPreviewLabelMinFont;
      l.text = m.fit(plain, room, l.size);
    }
    l.box =
        m.box(l.text, l.size, false, c.x + c.w / 2, c.y + c.h + kPreviewLabelHeight / 2, 0.5, 0.5);
    // Nothing fits (a cell a few pixels wide): no label rather than one over the neighbours.
    if (!l.box.inside(bounds)) {
      l.text.clear();
      l.box = {c.x + c.w / 2, c.y + c.h + kPreviewLabelHeight / 2, 0, 0};
    }
    out.push_back(l);
  }
  return out;
}

Vec2 PreviewLayout::toPixel(size_t cell, Vec3 p) const {
  const Vec3 q = basis.apply(p);
  const PreviewCell& c = cells[cell];
  return {c.x + c.w / 2 + (q.x - center.x) * scale, c.y + c.h / 2 - (q.y - center.y) * scale};
}

std::string renderPreview(const Animation& anim, const Mesh& rest, const PreviewOptions& options,
                          PictureFormat format, Diagnostics& diag, PreviewLayout* layout_out) {
  PreviewLayout layout;
  const std::vector<double> frames =
      options.frames.empty() ? spreadFrames(anim.frames, kPreviewDefaultFrames) : options.frames;
  if (frames.size() > kMaxPreviewFrames)
    fail(ErrorKind::Usage, "--frames",
         "more than " + std::to_string(kMaxPreviewFrames) + " frames in one preview");
  layout.width = options.width;
  layout.height = options.height;
  layout.cells = layoutCells(frames, layout.width, layout.height);
  layout.labels = layoutPreviewLabels(layout.cells);
  layout.basis = viewBasis(options.view);
  std::vector<PreviewLayout::Domain> domains;
  std::vector<ViewPositions> views =
      evaluateFrames(anim, rest, frames, layout.basis, options.threads, diag, domains);
  if (options.show_domain) {
    layout.show_domain = true;
    layout.domains = domains;
    // The boxes fit the cells too.
    for (const PreviewLayout::Domain& d : domains)
      views.push_back(project(d.corners, layout.basis, "the domain"));
  }
  fitView(views, layout);
  if (options.show_domain) views.resize(views.size() - domains.size());
  const std::vector<SurfacePtr> cells = renderCells(rest, views, layout, options.threads);
  std::string bytes = renderPicture(format, layout.width, layout.height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t i = 0; i < cells.size(); ++i) {
      cairo_set_source_surface(cr, cells[i].get(), layout.cells[i].x, layout.cells[i].y);
      cairo_paint(cr);
    }
    if (layout.show_domain)
      for (size_t k = 0; k < layout.domains.size(); ++k)
        drawDomain(cr, layout, layout.domains[k],
                   layout.domains.size() > 1 ? std::to_string(k + 1) : std::string());
    drawLabels(cr, layout);
  });
  if (layout_out) *layout_out = layout;
  return bytes;
}

}  // namespace fcd
