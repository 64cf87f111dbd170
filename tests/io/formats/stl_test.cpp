#include "io/formats/stl/stl.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/format_test_util.h"
#include "io/mesh_encoding.h"
#include "io/openmesh_test_reader.h"

namespace fcd::test {
namespace {

TEST(StlFormat, BinaryFrameIsReadBackByOpenMesh) {
  const Mesh mesh = loadTestMesh("cube.obj");  // quads: written as two triangles each
  const std::vector<Vec3> moved = movedPositions(mesh);
  const std::string bytes = encodeFrame("stl", {}, mesh, {1, 0, moved, {}});
  const std::vector<uint32_t> tris = fanTriangles(mesh);
  ASSERT_EQ(bytes.size(), 84 + 50 * tris.size() / 3);
  ScratchDir dir("stl");
  writeBytes(dir / "f.stl", bytes);
  const OmRead r = readWithOpenMeshFile(dir / "f.stl");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.faces.size(), tris.size() / 3);
  // OpenMesh welds the corners back into the cube's 8 vertices; each triangle's corners are
  // the written positions.
  EXPECT_EQ(r.positions.size(), mesh.positions.size());
  for (size_t t = 0; t < r.faces.size(); ++t) {
    ASSERT_EQ(r.faces[t].size(), 3u);
    bool matched = false;
    for (int rot = 0; rot < 3 && !matched; ++rot) {
      matched = true;
      for (int k = 0; k < 3; ++k) {
        const Vec3& got =
            r.positions[static_cast<size_t>(r.faces[t][static_cast<size_t>((k + rot) % 3)])];
        const Vec3& want = moved[tris[3 * t + static_cast<size_t>(k)]];
        for (int c = 0; c < 3; ++c) matched = matched && std::fabs(got[c] - want[c]) <= 2e-7;
      }
    }
    EXPECT_TRUE(matched) << "triangle " << t;
  }
}

TEST(StlFormat, ReaderWeldsAndSaysSo) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  const std::string bytes = encodeFrame("stl", {}, mesh, {1, 0, mesh.positions, {}});
  Diagnostics diag;
  const Mesh back = builtinFormats().byName("stl")->read(bytes, "s.stl", diag);
  EXPECT_EQ(back.positions.size(), mesh.positions.size());
  EXPECT_EQ(back.faceCount(), mesh.faceCount());
  ASSERT_EQ(diag.warnings().size(), 1u);
  EXPECT_NE(diag.warnings()[0].find("welded"), std::string::npos);
}

TEST(StlFormat, AsciiStlIsRead) {
  const std::string text =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n";
  Diagnostics diag;
  const Mesh m = builtinFormats().byName("stl")->read(text, "a.stl", diag);
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.faceCount(), 1u);
  EXPECT_EQ(m.positions[1], (Vec3{1, 0, 0}));
}

TEST(StlFormat, NeitherBinaryNorAsciiIsRejected) {
  Diagnostics diag;
  std::string bytes(84 + 50 + 7, '\0');  // binary count 0 but the wrong size
  EXPECT_THROW(checkStlHeader(bytes, "x.stl"), Error);
  EXPECT_THROW(checkStlHeader("solid x\nfacet normal 0 0 1\n", "x.stl"), Error);  // no endsolid
}

}  // namespace
}  // namespace fcd::test
