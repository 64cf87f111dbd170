#include "render/mesh_preview.h"

#include <gtest/gtest.h>

#include <cmath>

#include "anim/animation.h"
#include "core/error.h"
#include "deform/domain.h"
#include "io/mesh_input.h"
#include "render/picture_read.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::Image;
using test::Pixel;

Mesh loadTestMesh(const std::string& name) {
  Diagnostics diag;
  return loadMesh(test::testdata("meshes/" + name), "", builtinFormats(), diag);
}

// The deformed surface is tinted blue; the rest pose is grey; the background white.
bool isSurface(const Pixel& p) {
  return p.b - p.r > 12;
}
bool isRest(const Pixel& p) {
  return p.r < 250 && std::abs(p.b - p.r) <= 3;
}

// Bounding box of the pixels matching |pred| in |cell|'s drawing area, relative to the cell.
template <typename Pred>
std::array<int, 4> cellBounds(const Image& img, const PreviewCell& c, Pred pred) {
  int box[4] = {-1, -1, -1, -1};
  const int x0 = static_cast<int>(c.x), y0 = static_cast<int>(c.y);
  EXPECT_TRUE(test::pixelBounds(img, x0, y0, x0 + static_cast<int>(c.w), y0 + static_cast<int>(c.h),
                                pred, box));
  return {box[0] - x0, box[1] - y0, box[2] - x0, box[3] - y0};
}

// A pure translation along x: Tx(u) constant 0.5 at frame 1 and 1.5 at frame 11. The cube
// (2 units wide) seen from the front moves right by exactly the translation times the scale,
// where the scale is measured from the picture itself (silhouette pixels per world unit).
TEST(MeshPreview, TranslationMovesTheSilhouetteByTheExpectedPixels) {
  const Animation anim = parseAnimation(R"js({"version": 1, "frames": {"start": 1, "end": 11},
      "channels": [{"target": "Tx(u)", "keys": [
        {"frame": 1, "curve": {"degree": 1, "values": [0.5, 0.5]}},
        {"frame": 11, "curve": {"degree": 1, "values": [1.5, 1.5]}}]}]})js",
                                        "shift.json");
  const Mesh cube = loadTestMesh("cube.obj");
  PreviewOptions options;
  options.frames = {1, 11};
  options.width = 800;
  options.height = 400;
  Diagnostics diag;
  PreviewLayout layout;
  const Image img =
      test::readPng(renderPreview(anim, cube, options, PictureFormat::Png, diag, &layout));
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 400);
  ASSERT_EQ(layout.cells.size(), 2u);

  const auto a = cellBounds(img, layout.cells[0], isSurface);
  const auto b = cellBounds(img, layout.cells[1], isSurface);
  const double px_per_unit = (a[2] - a[0] + 1) / 2.0;  // the cube is 2 units wide
  EXPECT_NEAR(px_per_unit, layout.scale, 1.0);
  EXPECT_NEAR(b[2] - b[0], a[2] - a[0], 1) << "same scale in every cell";
  EXPECT_NEAR(b[0] - a[0], 1.0 * px_per_unit, 1.5) << "frame 11 is 1 unit right of frame 1";
  EXPECT_NEAR(b[1], a[1], 1);
  EXPECT_NEAR(b[3], a[3], 1);
  // The faint rest pose shows behind the first cell only, 0.5 units left of frame 1.
  const auto rest = cellBounds(img, layout.cells[0], isRest);
  EXPECT_NEAR(a[0] - rest[0], 0.5 * px_per_unit, 1.5);
  int none[4];
  const PreviewCell& c1 = layout.cells[1];
  EXPECT_FALSE(test::pixelBounds(img, static_cast<int>(c1.x), static_cast<int>(c1.y),
                                 static_cast<int>(c1.x + c1.w), static_cast<int>(c1.y + c1.h),
                                 isRest, none));
  // The union of the rest pose and every frame (x from 0 to 2 + 1.5) fits a cell and fills it.
  EXPECT_LE(3.5 * px_per_unit, layout.cells[0].w);
  EXPECT_GE(3.5 * px_per_unit, 0.8 * layout.cells[0].w);
}

// The cells show what `deform` writes: the silhouette of each cell is the bounding box of the
// OBJ that `fcdeform deform` writes for that frame (read back with tinyobjloader), projected
// with the preview's camera.
TEST(MeshPreview, CellsMatchTheDeformedObjFiles) {
  test::ScratchDir dir("preview");
  const std::string anim_path = test::testdata("anim/taper_twist.json");
  const std::string mesh_path = test::testdata("meshes/spot.obj");
  const auto r = test::runCli({"deform", anim_path, mesh_path, "-o", dir.str(), "--frames",
                               "24-48x24", "--name", "spot.{frame}.obj"});
  ASSERT_EQ(r.code, 0) << r.err;

  const Animation anim = loadAnimation(anim_path);
  const Mesh spot = loadTestMesh("spot.obj");
  for (const View view : {View::Front, View::Iso}) {
    PreviewOptions options;
    options.frames = {24, 48};
    options.view = view;
    Diagnostics diag;
    PreviewLayout layout;
    const Image img =
        test::readPng(renderPreview(anim, spot, options, PictureFormat::Png, diag, &layout));
    for (size_t cell = 0; cell < 2; ++cell) {
      const int frame = options.frames[cell];
      const auto positions = test::objPositions(dir / ("spot." + std::to_string(frame) + ".obj"));
      ASSERT_EQ(positions.size(), spot.positions.size());
      double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
      for (const Vec3& p : positions) {
        const Vec2 q = layout.toPixel(cell, p);
        lo_x = std::min(lo_x, q.x);
        hi_x = std::max(hi_x, q.x);
        lo_y = std::min(lo_y, q.y);
        hi_y = std::max(hi_y, q.y);
      }
      const PreviewCell& c = layout.cells[cell];
      const auto box = cellBounds(img, c, isSurface);
      SCOPED_TRACE(viewName(view) + " frame " + std::to_string(frame));
      EXPECT_NEAR(box[0] + c.x, lo_x, 1.5);
      EXPECT_NEAR(box[2] + 1 + c.x, hi_x, 1.5);
      EXPECT_NEAR(box[1] + c.y, lo_y, 1.5);
      EXPECT_NEAR(box[3] + 1 + c.y, hi_y, 1.5);
    }
  }
}

TEST(MeshPreview, DefaultsToFourFramesSpreadOverTheRange) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  const Mesh cube = loadTestMesh("cube.obj");
  Diagnostics diag;
  PreviewLayout layout;
  const Image img =
      test::readPng(renderPreview(anim, cube, PreviewOptions{}, PictureFormat::Png, diag, &layout));
  ASSERT_EQ(layout.cells.size(), 4u);
  EXPECT_EQ(layout.cells[0].frame, 1);
  EXPECT_EQ(layout.cells[3].frame, 48);
  EXPECT_EQ(img.width, 4 * kPreviewCellSize);
  EXPECT_EQ(img.height, kPreviewCellSize);
  // Each cell has a label under it: dark pixels in the strip below the drawing area.
  for (const PreviewCell& c : layout.cells) {
    int box[4];
    EXPECT_TRUE(test::pixelBounds(
        img, static_cast<int>(c.x), static_cast<int>(c.y + c.h), static_cast<int>(c.x + c.w),
        img.height, [](const Pixel& p) { return p.r < 100; }, box));
  }
}

// Each camera is a right-handed orthonormal frame looking along its axis.
TEST(MeshPreview, ViewsLookAlongTheirAxes) {
  const ViewBasis front = viewBasis(View::Front), side = viewBasis(View::Side),
                  top = viewBasis(View::Top), iso = viewBasis(View::Iso);
  for (const ViewBasis& b : {front, side, top, iso}) {
    const Vec3 c = cross(b.right, b.up);
    EXPECT_NEAR(c.x, b.toward.x, 1e-15);
    EXPECT_NEAR(c.y, b.toward.y, 1e-15);
    EXPECT_NEAR(c.z, b.toward.z, 1e-15);
    EXPECT_NEAR(length(b.right), 1, 1e-15);
    EXPECT_NEAR(length(b.up), 1, 1e-15);
  }
  EXPECT_EQ(front.toward, (Vec3{0, 0, 1}));
  EXPECT_EQ(side.toward, (Vec3{1, 0, 0}));
  EXPECT_EQ(top.toward, (Vec3{0, 1, 0}));
  EXPECT_EQ(parseView("iso"), View::Iso);
  EXPECT_FALSE(parseView("back"));
}

TEST(MeshPreview, RefusesTooManyFramesAndTooSmallSizes) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  const Mesh cube = loadTestMesh("cube.obj");
  Diagnostics diag;
  PreviewOptions many;
  for (int f = 0; f <= static_cast<int>(kMaxPreviewFrames); ++f) many.frames.push_back(f);
  PreviewOptions tiny;
  tiny.width = 40;
  tiny.height = 40;
  for (const PreviewOptions& o : {many, tiny}) {
    try {
      renderPreview(anim, cube, o, PictureFormat::Png, diag);
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Usage);
    }
  }
}

bool nearColor(const Pixel& p, Rgb c, int tolerance) {
  return std::abs(p.r - static_cast<int>(std::lround(c.r * 255))) <= tolerance &&
         std::abs(p.g - static_cast<int>(std::lround(c.g * 255))) <= tolerance &&
         std::abs(p.b - static_cast<int>(std::lround(c.b * 255))) <= tolerance;
}

// Whether a pixel within |radius| of (x, y) has colour |c|.
bool colorNear(const Image& img, Vec2 at, Rgb c, int radius = 1, int tolerance = 40) {
  const int x0 = static_cast<int>(std::lround(at.x)), y0 = static_cast<int>(std::lround(at.y));
  for (int y = y0 - radius; y <= y0 + radius; ++y)
    for (int x = x0 - radius; x <= x0 + radius; ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height &&
          nearColor(img.at(x, y), c, tolerance))
        return true;
  return false;
}

// Labels sit inside their cells however narrow the cells are: shrunk, then shortened; the
// dark pixels of each label strip are those of its label's box.
TEST(MeshPreview, LabelsStayInsideTheirCells) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  const Mesh cube = loadTestMesh("cube.obj");
  struct Case {
    int width, height, frames;
  };
  for (const Case& k : {Case{1600, 400, 4}, Case{600, 200, 6}, Case{300, 120, 6}, Case{800, 300, 8},
                        Case{1000, 400, 24}}) {
    SCOPED_TRACE(std::to_string(k.width) + "x" + std::to_string(k.height) + ", " +
                 std::to_string(k.frames) + " frames");
    PreviewOptions options;
    options.width = k.width;
    options.height = k.height;
    for (int f = 1; f <= k.frames; ++f) options.frames.push_back(f * 2);
    Diagnostics diag;
    PreviewLayout layout;
    const Image img =
        test::readPng(renderPreview(anim, cube, options, PictureFormat::Png, diag, &layout));
    ASSERT_EQ(layout.labels.size(), layout.cells.size());
    for (size_t i = 0; i < layout.cells.size(); ++i) {
      const PreviewCell& c = layout.cells[i];
      const PreviewLabel& l = layout.labels[i];
      SCOPED_TRACE("cell " + std::to_string(i) + ": '" + l.text + "'");
      EXPECT_TRUE(l.box.inside(c.bounds()));
      EXPECT_FALSE(l.text.empty());
      EXPECT_LE(l.size, kPreviewLabelFont);
      EXPECT_GE(l.size, kPreviewLabelMinFont);
      int box[4];
      ASSERT_TRUE(test::pixelBounds(
          img, static_cast<int>(c.x), static_cast<int>(c.y + c.h), static_cast<int>(c.x + c.w),
          static_cast<int>(c.y + c.h + kPreviewLabelHeight),
          [](const Pixel& p) { return p.r < 160; }, box));
      EXPECT_GE(box[0], std::floor(l.box.x) - 1);
      EXPECT_LE(box[2], std::ceil(l.box.right()) + 1);
      EXPECT_GE(box[1], std::floor(l.box.y) - 1);
      EXPECT_LE(box[3], std::ceil(l.box.bottom()) + 1);
    }
    if (layout.cells[0].w >= 300) {
      EXPECT_NE(layout.labels[0].text.find("rest pose"), std::string::npos);
      EXPECT_EQ(layout.labels[0].size, kPreviewLabelFont);
    }
  }
}

// A description whose domain is not the mesh's box, with its pivot off centre: the overlay
// draws that domain. Cube.obj spans [-1, 1] on each axis; nothing moves.
const char* kDomainAnim = R"js({"version": 1, "frames": {"start": 1, "end": 2},
    "domain": {"min": [-1.5, -1, -2], "max": [1, 2, 1]}, "pivot": [0.25, 0.5, 0.5],
    "channels": [{"target": "Tx(u)", "keys": [
      {"frame": 1, "curve": {"degree": 1, "values": [0, 0]}}]}]})js";

TEST(MeshPreview, ShowDomainDrawsTheBoxPivotAndAxes) {
  const Animation anim = parseAnimation(kDomainAnim, "domain.json");
  const Mesh cube = loadTestMesh("cube.obj");
  for (const View view : {View::Front, View::Iso, View::Top}) {
    SCOPED_TRACE(viewName(view));
    PreviewOptions options;
    options.frames = {1, 2};
    options.view = view;
    options.show_domain = true;
    Diagnostics diag;
    PreviewLayout layout;
    const Image img =
        test::readPng(renderPreview(anim, cube, options, PictureFormat::Png, diag, &layout));
    ASSERT_TRUE(layout.show_domain);
    ASSERT_EQ(layout.domains.size(), 1u);
    const Vec3 domain_min = layout.domains[0].corners[0], domain_max = layout.domains[0].corners[7];
    const Vec3 pivot = layout.domains[0].pivot;
    EXPECT_EQ(domain_min, (Vec3{-1.5, -1, -2}));
    EXPECT_EQ(domain_max, (Vec3{1, 2, 1}));
    EXPECT_NEAR(pivot.x, -1.5 + 0.25 * 2.5, 1e-12);
    EXPECT_NEAR(pivot.y, 0.5, 1e-12);
    EXPECT_NEAR(pivot.z, -0.5, 1e-12);
    for (size_t cell = 0; cell < layout.cells.size(); ++cell) {
      SCOPED_TRACE("cell " + std::to_string(cell));
      // The box fits the cell (the view is fitted to it too).
      const PreviewCell& c = layout.cells[cell];
      for (const Vec3 corner : {domain_min, domain_max}) {
        const Vec2 q = layout.toPixel(cell, corner);
        EXPECT_GE(q.x, c.x);
        EXPECT_LE(q.x, c.x + c.w);
        EXPECT_GE(q.y, c.y);
        EXPECT_LE(q.y, c.y + c.h);
      }
      // The outermost corner of the projected box away from the axes (which are drawn over
      // the box's edges) is drawn where the projection puts it, in the box's colour; a few
      // pixels further out from the box's centre there is no box.
      std::vector<Vec2> axis_points = {layout.toPixel(cell, domain_min)};
      for (int a = 0; a < 3; ++a) {
        Vec3 end = domain_min;
        end[a] = domain_max[a];
        axis_points.push_back(layout.toPixel(cell, end));
      }
      const Vec2 mid = layout.toPixel(cell, 0.5 * (domain_min + domain_max));
      Vec2 far = mid;
      for (const int k : {3, 5, 6, 7}) {
        const Vec3 corner{k & 1 ? domain_max.x : domain_min.x, k & 2 ? domain_max.y : domain_min.y,
                          k & 4 ? domain_max.z : domain_min.z};
        const Vec2 q = layout.toPixel(cell, corner);
        bool clear = true;
        for (const Vec2& a : axis_points) clear = clear && std::hypot(q.x - a.x, q.y - a.y) > 12;
        if (clear &&
            std::hypot(q.x - mid.x, q.y - mid.y) > std::hypot(far.x - mid.x, far.y - mid.y))
          far = q;
      }
      ASSERT_GT(std::hypot(far.x - mid.x, far.y - mid.y), 50);
      EXPECT_TRUE(colorNear(img, far, kDomainBoxColor));
      const double dx = far.x - mid.x, dy = far.y - mid.y, len = std::hypot(dx, dy);
      EXPECT_FALSE(
          colorNear(img, {far.x + 5 * dx / len, far.y + 5 * dy / len}, kDomainBoxColor, 0, 60));
      // The pivot's centre dot.
      EXPECT_TRUE(colorNear(img, layout.toPixel(cell, pivot), kDomainBoxColor, 0));
      // Each axis that is not along the line of sight, in its colour halfway along its edge.
      for (int a = 0; a < 3; ++a) {
        Vec3 end = domain_min;
        end[a] = domain_max[a];
        const Vec2 o = layout.toPixel(cell, domain_min), e = layout.toPixel(cell, end);
        if (std::hypot(e.x - o.x, e.y - o.y) < 6) continue;
        EXPECT_TRUE(colorNear(img, {0.5 * (o.x + e.x), 0.5 * (o.y + e.y)}, kDomainAxisColor[a]))
            << "uvw"[a];
      }
    }
    // Without --show-domain nothing has the box's colour.
    options.show_domain = false;
    const Image plain = test::readPng(renderPreview(anim, cube, options, PictureFormat::Png, diag));
    int box[4];
    EXPECT_FALSE(test::pixelBounds(
        plain, 0, 0, plain.width, plain.height,
        [](const Pixel& p) { return nearColor(p, kDomainBoxColor, 30); }, box));
  }
}

// Version 2: each deformer's box is drawn in its own space. The second deformer ("up": "x")
// has the rest mesh's box in its local frame; the first is turned 90 degrees about z, so its
// box's u axis runs along world +y.
TEST(MeshPreview, ShowDomainDrawsEachDeformerInItsSpace) {
  const Animation anim = parseAnimation(R"js({"version": 2, "frames": {"start": 1, "end": 2},
    "deformers": [
      {"space": {"origin": [0, 0, 0], "rotation": [0, 0, 90]},
       "domain": {"min": [0, -1, -1], "max": [2, 1, 1]},
       "channels": [{"target": "Rz(u)", "keys": [
         {"frame": 1, "curve": {"degree": 1, "values": [0, 30]}}]}]},
      {"up": "x", "channels": []}]})js",
                                        "v2.json");
  const Mesh cube = loadTestMesh("cube.obj");
  PreviewOptions options;
  options.frames = {1};
  options.show_domain = true;
  Diagnostics diag;
  PreviewLayout layout;
  renderPreview(anim, cube, options, PictureFormat::Png, diag, &layout);
  ASSERT_EQ(layout.domains.size(), 2u);
  // Local (2, −1, −1) (corner 1: the end of u) is world (1, 2, −1) after the turn about z.
  const Vec3 u_end = layout.domains[0].corners[1];
  EXPECT_NEAR(u_end.x, 1, 1e-15);
  EXPECT_NEAR(u_end.y, 2, 1e-15);
  EXPECT_NEAR(u_end.z, -1, 1e-15);
  // The second box is the cube's own box, whatever frame it is seen in.
  const Box rest = boundingBox(cube.positions);
  Box drawn{layout.domains[1].corners[0], layout.domains[1].corners[0]};
  for (const Vec3& c : layout.domains[1].corners)
    for (int a = 0; a < 3; ++a) {
      drawn.min[a] = std::min(drawn.min[a], c[a]);
      drawn.max[a] = std::max(drawn.max[a], c[a]);
    }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(drawn.min[a], rest.min[a], 1e-15);
    EXPECT_NEAR(drawn.max[a], rest.max[a], 1e-15);
  }
  // Its w axis (corner 4) runs along world +x.
  const Vec3 w = layout.domains[1].corners[4] - layout.domains[1].corners[0];
  EXPECT_GT(w.x, 0);
  EXPECT_EQ(w.y, 0);
  EXPECT_EQ(w.z, 0);
}

// The same input makes the same bytes, whatever the number of threads drawing the cells.
TEST(MeshPreview, SameInputSameBytesWithAnyThreadCount) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  const Mesh spot = loadTestMesh("spot.obj");
  for (const PictureFormat f : {PictureFormat::Png, PictureFormat::Svg}) {
    std::string first;
    for (const int threads : {1, 1, 3, 8, 0}) {
      PreviewOptions options;
      options.frames = {1, 12, 24, 36, 48};
      options.view = View::Iso;
      options.show_domain = true;
      options.threads = threads;
      Diagnostics diag;
      const std::string bytes = renderPreview(anim, spot, options, f, diag);
      if (first.empty()) first = bytes;
      EXPECT_TRUE(bytes == first) << "threads " << threads << ", format " << static_cast<int>(f);
    }
  }
}

TEST(MeshPreview, RefusesPositionsTooLargeToDraw) {
  // Each factor is within the description limits (1e15); their product (1e45) is not drawable.
  const Animation anim = parseAnimation(R"js({"version": 1, "frames": {"start": 1, "end": 2},
      "channels": [
        {"target": "Sx(u)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1e15, 1e15]}}]},
        {"target": "Sx(v)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1e15, 1e15]}}]},
        {"target": "Sx(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1e15, 1e15]}}]}]})js",
                                        "huge.json");
  Diagnostics diag;
  try {
    renderPreview(anim, loadTestMesh("cube.obj"), PreviewOptions{}, PictureFormat::Png, diag);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_NE(std::string(e.what()).find("frame 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fcd
