#include "io/ply_format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "io/format_test_util.h"
#include "io/openmesh_test_reader.h"

namespace fcd::test {
namespace {

// |a| and |b| list the same polygon, perhaps starting at another corner.
bool sameCycle(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  for (size_t r = 0; r < a.size(); ++r) {
    bool same = true;
    for (size_t k = 0; k < a.size() && same; ++k) same = a[k] == b[(k + r) % b.size()];
    if (same) return true;
  }
  return false;
}

std::vector<int> faceOf(const Mesh& m, size_t f) {
  std::vector<int> out;
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
    out.push_back(m.corners[k].v);
  return out;
}

void expectOpenMeshReadsFrame(const std::string& bytes, const Mesh& mesh,
                              const std::vector<Vec3>& moved, double tolerance) {
  ScratchDir dir("ply");
  writeBytes(dir / "frame.ply", bytes);
  const OmRead r = readWithOpenMeshFile(dir / "frame.ply");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.positions.size(), moved.size());
  for (size_t i = 0; i < moved.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(r.positions[i][k], moved[i][k], tolerance) << "vertex " << i;
  ASSERT_EQ(r.faces.size(), mesh.faceCount());
  for (size_t f = 0; f < mesh.faceCount(); ++f)
    ASSERT_TRUE(sameCycle(r.faces[f], faceOf(mesh, f))) << "face " << f;
}

TEST(PlyFormat, BinaryFrameIsReadBackByOpenMeshWithPositionsInOrder) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  const std::string bytes = encodeFrame("ply", {}, mesh, {7, 0, moved, {}});
  EXPECT_NE(bytes.find("format binary_little_endian 1.0"), std::string::npos);
  // float32 positions: within one float rounding of the doubles.
  expectOpenMeshReadsFrame(bytes, mesh, moved, 2e-7);
}

TEST(PlyFormat, AsciiFrameIsReadBackByOpenMeshWithinItsPrecision) {
  const Mesh mesh = loadTestMesh("cube.obj");  // quads
  const std::vector<Vec3> moved = movedPositions(mesh);
  WriteOptions o;
  o.ascii = true;
  o.precision = 5;
  const std::string bytes = encodeFrame("ply", o, mesh, {1, 0, moved, {}});
  EXPECT_NE(bytes.find("format ascii 1.0"), std::string::npos);
  expectOpenMeshReadsFrame(bytes, mesh, moved, 0.5e-5 + 1e-7);
}

TEST(PlyFormat, VertexNormalsAndColoursReachOpenMesh) {
  Mesh mesh = loadTestMesh("test_sphere.obj");  // one normal per vertex
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    mesh.colors.push_back({i % 2 ? 1.0 : 0.0, 0.5, static_cast<double>(i) / mesh.positions.size()});
  const std::vector<Vec3> moved = movedPositions(mesh), normals = movedNormals(mesh);
  const std::string bytes = encodeFrame("ply", {}, mesh, {1, 0, moved, normals});
  ScratchDir dir("ply");
  writeBytes(dir / "n.ply", bytes);
  const OmRead r = readWithOpenMeshFile(dir / "n.ply");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.normals.size(), mesh.positions.size());
  ASSERT_EQ(r.colors.size(), mesh.positions.size());
  std::vector<size_t> slot_of(mesh.positions.size());
  for (size_t s = 0; s < mesh.normal_vertex.size(); ++s)
    slot_of[static_cast<size_t>(mesh.normal_vertex[s])] = s;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(r.normals[i][k], normals[slot_of[i]][k], 2e-7);
      EXPECT_NEAR(r.colors[i][k], mesh.colors[i][k], 0.5 / 255 + 1e-9);
    }
  }
  // fcdeform's reader brings them back as one normal slot per vertex and colours in [0, 1].
  Diagnostics diag;
  const Mesh back = builtinFormats().byName("ply")->read(bytes, "n.ply", diag);
  ASSERT_EQ(back.normals.size(), mesh.positions.size());
  ASSERT_EQ(back.colors.size(), mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_EQ(back.normal_vertex[i], static_cast<int32_t>(i));
    EXPECT_NEAR(back.normals[i].y, normals[slot_of[i]].y, 2e-7);
    EXPECT_NEAR(back.colors[i].z, mesh.colors[i].z, 0.5 / 255 + 1e-6);
  }
  EXPECT_EQ(back.corners[0].vn, back.corners[0].v);
}

TEST(PlyFormat, ReaderKeepsTheFileVertexOrder) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  const std::string bytes = encodeFrame("ply", {}, mesh, {1, 0, moved, {}});
  Diagnostics diag;
  const Mesh back = builtinFormats().byName("ply")->read(bytes, "frame.ply", diag);
  ASSERT_EQ(back.positions.size(), moved.size());
  for (size_t i = 0; i < moved.size(); ++i)
    EXPECT_EQ(back.positions[i].x, static_cast<double>(static_cast<float>(moved[i].x))) << i;
  ASSERT_EQ(back.faceCount(), mesh.faceCount());
  for (size_t f = 0; f < mesh.faceCount(); ++f)
    EXPECT_TRUE(sameCycle(faceOf(back, f), faceOf(mesh, f)));
  EXPECT_TRUE(diag.warnings().empty());
}

// Three triangles on one edge: OpenMesh duplicates vertices to add the third, and fcdeform
// joins them back so that the vertex order and count are the file's.
TEST(PlyFormat, NonManifoldEdgesKeepTheFileVertices) {
  Mesh book;
  book.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  for (int page : {2, 3, 4}) {
    book.corners.push_back({0, -1, -1});
    book.corners.push_back({1, -1, -1});
    book.corners.push_back({page, -1, -1});
    book.face_offsets.push_back(static_cast<uint32_t>(book.corners.size()));
  }
  const std::string bytes = encodeFrame("ply", {}, book, {1, 0, book.positions, {}});
  ScratchDir dir("nm");
  writeBytes(dir / "book.ply", bytes);
  EXPECT_GT(readWithOpenMeshFile(dir / "book.ply").positions.size(), 5u);  // OpenMesh alone
  Diagnostics diag;
  const Mesh back = builtinFormats().byName("ply")->read(bytes, "book.ply", diag);
  EXPECT_EQ(back.positions, book.positions);
  ASSERT_EQ(back.faceCount(), 3u);
  for (size_t f = 0; f < 3; ++f) EXPECT_TRUE(sameCycle(faceOf(back, f), faceOf(book, f))) << f;
  EXPECT_TRUE(diag.warnings().empty());
}

TEST(PlyFormat, HeaderWithoutEndIsRejectedBeforeOpenMeshSeesIt) {
  // OpenMesh 9.0 loops forever on this one.
  const std::string bytes = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n";
  try {
    checkPlyHeader(bytes, "cut.ply");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_NE(std::string(e.what()).find("cut.ply:1: the PLY header has no end_header"),
              std::string::npos)
        << e.what();
  }
}

TEST(PlyFormat, CountsLargerThanTheFileAreRejected) {
  const std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n" +
      std::string(100, '\0');
  try {
    checkPlyHeader(bytes, "big.ply");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_NE(std::string(e.what()).find("truncated PLY"), std::string::npos) << e.what();
  }
}

TEST(PlyFormat, ATruncatedBodyIsAnErrorNotAHang) {
  const Mesh mesh = loadTestMesh("cube.obj");
  std::string bytes = encodeFrame("ply", {}, mesh, {1, 0, mesh.positions, {}});
  bytes.resize(bytes.size() - 40);
  Diagnostics diag;
  EXPECT_THROW(builtinFormats().byName("ply")->read(bytes, "t.ply", diag), Error);
}

}  // namespace
}  // namespace fcd::test
