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
