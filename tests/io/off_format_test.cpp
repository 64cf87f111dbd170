#include "io/off_format.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/format_test_util.h"
#include "io/openmesh_test_reader.h"

namespace fcd::test {
namespace {

TEST(OffFormat, FrameIsReadBackByOpenMeshWithinItsPrecision) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const std::vector<Vec3> moved = movedPositions(mesh, 2);
  WriteOptions o;
  o.precision = 7;
  const std::string bytes = encodeFrame("off", o, mesh, {3, 0, moved, {}});
  EXPECT_EQ(bytes.rfind("OFF\n", 0), 0u);
  ScratchDir dir("off");
  writeBytes(dir / "f.off", bytes);
  const OmRead r = readWithOpenMeshFile(dir / "f.off");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.positions.size(), moved.size());
  // OpenMesh's default points are float32: the text's rounding plus one float rounding.
  for (size_t i = 0; i < moved.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(r.positions[i][k], moved[i][k], 0.5e-7 + 4e-7 * std::fabs(moved[i][k])) << i;
  EXPECT_EQ(r.faces.size(), mesh.faceCount());
}

TEST(OffFormat, NormalsMakeANoffFileThatOpenMeshReads) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  const std::vector<Vec3> moved = movedPositions(mesh), normals = movedNormals(mesh);
  const std::string bytes = encodeFrame("off", {}, mesh, {3, 0, moved, normals});
  EXPECT_EQ(bytes.rfind("NOFF\n", 0), 0u);
  ScratchDir dir("off");
  writeBytes(dir / "n.off", bytes);
  const OmRead r = readWithOpenMeshFile(dir / "n.off");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.normals.size(), mesh.positions.size());
  for (size_t s = 0; s < normals.size(); ++s)
    EXPECT_NEAR(r.normals[static_cast<size_t>(mesh.normal_vertex[s])].x, normals[s].x, 1e-6);
}

TEST(OffFormat, ReaderKeepsTheFileVertexOrder) {
  const Mesh mesh = loadTestMesh("cornell_box.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  WriteOptions o;
  o.precision = 9;
  const std::string bytes = encodeFrame("off", o, mesh, {1, 0, moved, {}});
  Diagnostics diag;
  const Mesh back = builtinFormats().byName("off")->read(bytes, "f.off", diag);
  ASSERT_EQ(back.positions.size(), moved.size());
  // OpenMesh's OFF reader parses float32, whatever the mesh's point type.
  for (size_t i = 0; i < moved.size(); ++i)
    ASSERT_NEAR(back.positions[i].z, moved[i].z, 0.6e-9 + 6e-8 * std::fabs(moved[i].z)) << i;
  EXPECT_EQ(back.faceCount(), mesh.faceCount());
}

// OpenMesh's stream reader reused the previous file's variant: a NOFF after an OFF read
// garbage (regression).
TEST(OffFormat, VariantsReadInAnyOrder) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  const std::vector<Vec3> moved = movedPositions(mesh), normals = movedNormals(mesh);
  WriteOptions o;
  o.precision = 7;
  const std::string plain = encodeFrame("off", o, mesh, {1, 0, moved, {}});
  const std::string with_normals = encodeFrame("off", o, mesh, {1, 0, moved, normals});
  const FormatRegistry registry = builtinFormats();
  const FormatDescriptor& off = *registry.byName("off");
  for (const std::string* bytes : {&plain, &with_normals, &plain, &with_normals}) {
    Diagnostics diag;
    const Mesh back = off.read(*bytes, "v.off", diag);
    ASSERT_EQ(back.positions.size(), moved.size());
    EXPECT_NEAR(back.positions[5].x, moved[5].x, 1e-6);
    EXPECT_EQ(back.faceCount(), mesh.faceCount());
    EXPECT_EQ(back.normals.size(), bytes == &plain ? 0u : mesh.positions.size());
  }
}

TEST(OffFormat, HugeCountsAreRejectedBeforeOpenMeshSeesThem) {
  // OpenMesh 9.0 aborts trying to reserve this much.
  for (const std::string bytes : {"OFF\n999999999999 1 0\n0 0 0\n", "OFF 99999999 99999999 0\n"}) {
    try {
      checkOffHeader(bytes, "big.off");
      FAIL() << "accepted " << bytes;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
      EXPECT_NE(std::string(e.what()).find("big.off"), std::string::npos);
    }
  }
}

TEST(OffFormat, HeaderChecksNameTheLine) {
  try {
    checkOffHeader("OFF\n# a comment\n\nthree faces\n", "bad.off");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "bad.off:4: the OFF counts line needs non-negative vertex and face counts");
  }
  EXPECT_THROW(checkOffHeader("PLY\n", "x.off"), Error);
  EXPECT_THROW(checkOffHeader("4OFF\n1 1 0\n", "x.off"), Error);
}

}  // namespace
}  // namespace fcd::test
