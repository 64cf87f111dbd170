#include "io/draco_format.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "deform/domain.h"
#include "io/format_test_util.h"
#include "io/mesh_encoding.h"

#include <draco/compression/decode.h>

namespace fcd::test {
namespace {

// Half a quantisation step (Draco quantises over the largest extent of the bounding box), plus
// the float32 arithmetic of Draco's quantiser: a few float steps at the largest coordinate.
double halfStep(const std::vector<Vec3>& positions, int bits) {
  const Box b = boundingBox(positions);
  const double extent = std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z});
  double largest = 0;
  for (const Vec3& p : positions)
    largest = std::max({largest, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return 0.5 * extent / ((1 << bits) - 1) + std::ldexp(largest, -21);
}

// Decodes with the Draco library directly (not fcdeform's reader): positions per point.
std::vector<Vec3> dracoLibraryPositions(const std::string& bytes, size_t* faces) {
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  draco::Decoder decoder;
  auto mesh = decoder.DecodeMeshFromBuffer(&buffer);
  EXPECT_TRUE(mesh.ok()) << mesh.status().error_msg_string();
  if (!mesh.ok()) return {};
  const draco::PointAttribute* att =
      mesh.value()->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  std::vector<Vec3> out;
  for (draco::PointIndex p(0); p < mesh.value()->num_points(); ++p) {
    float v[3];
    att->GetMappedValue(p, v);
    out.push_back({v[0], v[1], v[2]});
  }
  *faces = mesh.value()->num_faces();
  return out;
}

void expectWithin(const std::vector<Vec3>& got, const std::vector<Vec3>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(got[i][k], want[i][k], tol) << "vertex " << i;
}

TEST(DracoFormat, DracoDecodesPositionsInOrderWithinHalfAStep) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  for (int bits : {8, 14, 20}) {
    WriteOptions o;
    o.draco_bits = bits;
    size_t faces = 0;
    const std::vector<Vec3> got =
        dracoLibraryPositions(encodeFrame("draco", o, mesh, {1, 0, moved, {}}), &faces);
    expectWithin(got, moved, halfStep(moved, bits));
    EXPECT_EQ(faces, fanTriangles(mesh).size() / 3);
  }
}

TEST(DracoFormat, FewerBitsMakeASmallerFileAndZeroBitsIsExactFloat) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  WriteOptions coarse, lossless;
  coarse.draco_bits = 8;
  lossless.draco_bits = 0;
  const std::string small = encodeFrame("draco", coarse, mesh, {1, 0, moved, {}});
  const std::string exact = encodeFrame("draco", lossless, mesh, {1, 0, moved, {}});
  EXPECT_LT(small.size(), encodeFrame("draco", {}, mesh, {1, 0, moved, {}}).size());
  size_t faces = 0;
  const std::vector<Vec3> got = dracoLibraryPositions(exact, &faces);
  ASSERT_EQ(got.size(), moved.size());
  for (size_t i = 0; i < moved.size(); ++i)
    EXPECT_EQ(got[i].y, static_cast<double>(static_cast<float>(moved[i].y)));
}

TEST(DracoFormat, QuadsAreSplitAndNormalsCarried) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  const std::vector<Vec3> moved = movedPositions(mesh), normals = movedNormals(mesh);
  const std::string bytes = encodeFrame("draco", {}, mesh, {1, 0, moved, normals});
  Diagnostics diag;
  const Mesh back = builtinFormats().byName("draco")->read(bytes, "f.drc", diag);
  expectWithin(back.positions, moved, halfStep(moved, 14));
  ASSERT_EQ(back.normals.size(), mesh.positions.size());
  for (size_t s = 0; s < normals.size(); ++s) {
    const Vec3& n = back.normals[static_cast<size_t>(mesh.normal_vertex[s])];
    EXPECT_GT(dot(n, normals[s]), 0.999) << s;  // 10-bit octahedral normals
  }
}

TEST(DracoFormat, TheDracoDecoderToolReadsTheFile) {
  if (std::system("command -v draco_decoder >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "draco_decoder (Debian package draco) is not installed";
  const Mesh mesh = loadTestMesh("cube.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  ScratchDir dir("drc");
  writeBytes(dir / "f.drc", encodeFrame("draco", {}, mesh, {1, 0, moved, {}}));
  const std::string cmd =
      "draco_decoder -i '" + (dir / "f.drc") + "' -o '" + (dir / "f.obj") + "' >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  expectWithin(objPositions(dir / "f.obj"), moved, halfStep(moved, 14) + 0.5e-6);  // + its %f text
}

TEST(DracoFormat, ReaderTakesTheDracoEncoderToolsOutput) {
  if (std::system("command -v draco_encoder >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "draco_encoder (Debian package draco) is not installed";
  ScratchDir dir("drc");
  const std::string cmd = "draco_encoder -i '" + testdata("meshes/test_sphere.obj") + "' -o '" +
                          (dir / "s.drc") + "' >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  Diagnostics diag;
  const Mesh m = builtinFormats().byName("draco")->read(readText(dir / "s.drc"), "s.drc", diag);
  checkMesh(m, "s.drc");
  EXPECT_EQ(m.faceCount(), 224u);
  const Box b = boundingBox(m.positions);
  EXPECT_NEAR(b.max.y, 1.0, 1e-3);  // a unit sphere
}

TEST(DracoFormat, GarbageIsAnErrorNamingTheFile) {
  Diagnostics diag;
  try {
    builtinFormats().byName("draco")->read("DRACO and then nonsense", "g.drc", diag);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(std::string(e.what()).rfind("g.drc: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace fcd::test
