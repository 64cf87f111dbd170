#include "io/formats/ply/ply_guard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "io/byte_order.h"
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
  FormatOptions o;
  o.set("ascii", 1);
  o.set("precision", 5);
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
    guardPlyFile(bytes, "cut.ply");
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
    guardPlyFile(bytes, "big.ply");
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

// The message guardPlyFile gives for |bytes|, or "accepted".
std::string plyError(const std::string& bytes) {
  try {
    guardPlyFile(bytes, "t.ply");
    return "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid) << e.what();
    return e.what();
  }
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

// A binary little-endian PLY of one triangle: |vertex| and |face| are the property lines after
// x, y, z and the face's, |tail| what follows end_header (12 bytes a vertex, 13 a face).
std::string binaryPly(const std::string& face_decl = "property list uchar int vertex_indices\n",
                      const std::string& before_end = "") {
  std::string b = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + kXyz +
                  "element face 1\n" + face_decl + before_end + "end_header\n";
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) appendF32(b, x);
  b += '\3';
  for (std::int32_t i : {0, 1, 2}) appendI32(b, i);
  return b;
}

// Fuzz finding ply-timeout-077e9f8a: "format binary_little_endian com". OpenMesh 9.0 reads
// the version as a float; the failed extraction leaves the stream failed, and its header loop
// (which checks only bad()) re-reads the last keyword forever.
TEST(PlyFormat, AVersionThatIsNotANumberIsRefused) {
  EXPECT_EQ(
      plyError("ply\nformat binary_little_endian com\nelement vertex 3\n" + kXyz + "end_header\n"),
      "t.ply:2: the PLY format version must be a number such as 1.0, not 'com'");
  EXPECT_EQ(plyError("ply\nformat ascii 1e99\nend_header\n"),
            "t.ply:2: the PLY format version must be a number such as 1.0, not '1e99'");
  // A count past 2^32 - 1 fails the same way.
  EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 4294967296\n" + kXyz + "end_header\n"),
            "t.ply:3: element 'vertex' has no valid count ('4294967296')");
}

// What OpenMesh is given for |bytes|, read back through the PLY reader.
Mesh readPly(const std::string& bytes, Diagnostics& diag) {
  return builtinFormats().byName("ply")->read(bytes, "t.ply", diag);
}

// |bytes| with its header's line ends (up to end_header's) replaced by |end|.
std::string withHeaderLineEnds(std::string bytes, const std::string& end) {
  const std::size_t header = bytes.find("end_header\n") + 11;
  std::string out;
  for (std::size_t k = 0; k < header; ++k) out += bytes[k] == '\n' ? end : std::string(1, bytes[k]);
  return out + bytes.substr(header);
}

// OpenMesh counts 12 bytes from the end of the word before end_header to find a binary body: a
// comment line, trailing blanks or a bare-CR line end there moved it. It is given a minimal
// header now, so any header layout reads right.
TEST(PlyFormat, TheBinaryBodyStartsAfterTheEndHeaderLine) {
  const std::vector<Vec3> want = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::string layouts[] = {
      binaryPly(),
      binaryPly("property list uchar int vertex_indices\n", "comment last\n"),
      binaryPly("property list uchar int vertex_indices  \n"),
      withHeaderLineEnds(binaryPly(), "\r\n"),
      withHeaderLineEnds(binaryPly("property list uchar int vertex_indices \t\n"), "\r\n"),
      withHeaderLineEnds(binaryPly(), "\r"),
      "\n\n" + binaryPly().substr(0, 4) + "\n" + binaryPly().substr(4),  // blank lines: no
  };
  for (std::size_t i = 0; i + 1 < std::size(layouts); ++i) {
    EXPECT_EQ(plyError(layouts[i]), "accepted") << i;
    Diagnostics diag;
    const Mesh m = readPly(layouts[i], diag);
    EXPECT_EQ(m.positions, want) << i;
    ASSERT_EQ(m.faceCount(), 1u) << i;
    EXPECT_TRUE(diag.warnings().empty()) << i;
  }
  EXPECT_EQ(plyError(layouts[std::size(layouts) - 1]),
            "t.ply:1: not a PLY file (it does not start with a 'ply' line)");
  // A bare-CR header ends at its CR even when the body's first byte is an LF (0x0a).
  std::string cr = withHeaderLineEnds(binaryPly(), "\r");
  const std::size_t body = cr.find("end_header\r") + 11;
  cr[body] = '\n';  // x of vertex 0: 0x0000000a, a tiny denormal
  Diagnostics diag;
  const Mesh m = readPly(cr, diag);
  EXPECT_GT(m.positions[0].x, 0);
  EXPECT_LT(m.positions[0].x, 1e-40);
  EXPECT_EQ(m.positions[2], (Vec3{0, 1, 0}));
  EXPECT_EQ(plyError(binaryPly("property list uchar int vertex_indices\n", "end_header x\n")),
            "t.ply:9: end_header must be a line of its own");
}

// OpenMesh gets the vertex element with what it reads and the face element with only its
// vertex_indices; other properties and elements are dropped wherever they are.
TEST(PlyFormat, OpenMeshIsGivenAMinimalPly) {
  const std::string head = "ply\nformat ascii 1.0\ncomment c\nelement vertex 3\n" + kXyz +
                           "property float quality\nproperty list uchar int tags\n"
                           "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                           "element material 1\nproperty float shine\n"
                           "element face 1\nproperty uchar flags\n"
                           "property list int uint vertex_index\nproperty list uchar float uv\n"
                           "element extra 1\nproperty float e\nend_header\n";
  const std::string body =
      "0 0 0 0.5 2 7 8 255 0 0\n1 0 0 1 0 0 255 0\n0 1 0 2 1 9 0 0 255\n0.9\n"
      "3 3 0 1 2 2 0.5 0.5\nnot read\n";
  const GuardedPly g = guardPlyFile(head + body, "t.ply");
  EXPECT_EQ(g.bytes, "ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz +
                         "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                         "element face 1\nproperty list int uint vertex_indices\nend_header\n"
                         "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n");
  EXPECT_EQ(*g.input.vertices, 3u);
  EXPECT_EQ(*g.input.faces, 1u);
  Diagnostics diag;
  const Mesh m = readPly(head + body, diag);
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[1], (Vec3{0, 1, 0}));
  EXPECT_EQ(m.positions[1], (Vec3{1, 0, 0}));
  // Binary: the same, with the list count written as int.
  std::string b = "ply\nformat binary_big_endian 1.0\nelement vertex 3\n" + kXyz +
                  "property list uchar short tags\nelement face 1\nproperty uchar flags\n"
                  "property list uint16 int vertex_indices\nelement extra 2\nproperty short e\n"
                  "end_header\n";
  for (float x : {0.f, 0.f, 0.f}) appendF32(b, x, true);
  b += std::string("\x01\x00\x07", 3);  // tags: one short
  for (float x : {1.f, 0.f, 0.f}) appendF32(b, x, true);
  b += '\0';
  for (float x : {0.f, 1.f, 0.f}) appendF32(b, x, true);
  b += '\0';
  b += std::string("\x05\x00\x03", 3);  // flags, count
  for (std::uint32_t i : {0u, 1u, 2u}) appendU32(b, i, true);
  b += std::string(4, '\0');
  Diagnostics bdiag;
  const Mesh bm = readPly(b, bdiag);
  EXPECT_EQ(bm.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  ASSERT_EQ(bm.faceCount(), 1u);
  EXPECT_TRUE(bdiag.warnings().empty());
}

TEST(PlyFormat, TheBinaryBodyIsScannedRecordByRecord) {
  std::string b = binaryPly();
  const std::size_t face = b.size() - 13;
  b[face] = '\xff';
  EXPECT_EQ(plyError(b), "t.ply: byte " + std::to_string(face) +
                             ": face 0 claims a list of 255 entries, more than the rest of the "
                             "file holds (damaged file?)");
  b = binaryPly();
  b[b.size() - 4] = 3;
  EXPECT_EQ(plyError(b), "t.ply: byte " + std::to_string(b.size() - 4) +
                             ": face 0: vertex index 3 is out of range (3 vertices)");
  b = binaryPly("property list int int vertex_indices\n");
  b.insert(b.size() - 12, std::string(3, '\0'));                   // a 4-byte count
  for (std::size_t k = 16; k > 12; --k) b[b.size() - k] = '\xff';  // -1: 4294967295 to OpenMesh
  EXPECT_EQ(plyError(b), "t.ply: byte " + std::to_string(b.size() - 16) +
                             ": face 0 claims a list of -1 entries, more than the rest of the "
                             "file holds (damaged file?)");
  // Bytes after the last element are ignored, with a warning (OpenMesh's own test file
  // cube-minimal-extra-elements-binary.ply has some).
  Diagnostics diag;
  EXPECT_EQ(readPly(binaryPly() + "xyz", diag).faceCount(), 1u);
  EXPECT_EQ(diag.warnings(),
            std::vector<std::string>{"t.ply: byte " + std::to_string(binaryPly().size()) +
                                     ": 3 bytes follow the last element the header declares; "
                                     "they are ignored"});
  // Lists in other elements are walked too.
  b = binaryPly("property list uchar int vertex_indices\n",
                "element extra 1\nproperty list uchar double d\n");
  EXPECT_EQ(plyError(b + "\x02" + std::string(16, '\0')), "accepted");
  EXPECT_EQ(plyError(b + "\x03" + std::string(16, '\0')),
            "t.ply: byte " + std::to_string(b.size()) +
                ": extra 0 claims a list of 3 entries, more than the rest of the file holds "
                "(damaged file?)");
}

TEST(PlyFormat, PropertiesOpenMeshMisreadsAreRefused) {
  // What OpenMesh does not get cannot be misread: lists anywhere, face properties before
  // vertex_indices, any integer list count.
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n";
  EXPECT_EQ(plyError(head + "property int x\nproperty float y\nproperty float z\nend_header\n"),
            "t.ply:4: property 'x' of element 'vertex' must be float or double for OpenMesh 9.0, "
            "not 'int'");
  EXPECT_EQ(plyError(head + kXyz + "property double red\nend_header\n"),
            "t.ply:7: colour property 'red' of element 'vertex' is a double, which OpenMesh 9.0 "
            "misreads (convert it to uchar or float, e.g. with MeshLab or trimesh)");
  EXPECT_EQ(plyError(head + kXyz + "property list uchar float extra\nend_header\n" +
                     std::string(39, '\0')),
            "accepted");
  std::string flags = binaryPly("property uchar flags\nproperty list uchar int vertex_indices\n");
  flags.insert(flags.size() - 13, 1, '\x09');
  EXPECT_EQ(plyError(flags), "accepted");
  std::string uint_count = binaryPly("property list uint int vertex_indices\n");
  uint_count.insert(uint_count.size() - 12, 3, '\0');
  EXPECT_EQ(plyError(uint_count), "accepted");
  EXPECT_EQ(plyError(binaryPly("property list float int vertex_indices\n")),
            "t.ply:8: the count type of list 'vertex_indices' must be an integer type, not "
            "'float'");
  EXPECT_EQ(plyError(binaryPly("property uchar flags\n")),
            "t.ply:7: the face element has no 'vertex_indices' list");
  EXPECT_EQ(plyError(head + "property float x\nproperty float y\nend_header\n"),
            "t.ply:3: the vertex element needs the properties x, y and z, once each");
}

TEST(PlyFormat, TheAsciiBodyIsReadAsOpenMeshReadsIt) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz +
                           "element face 1\nproperty list uchar int vertex_indices\n";
  // Words, whatever the lines; a comment before end_header is harmless in ASCII.
  EXPECT_EQ(plyError(head + "comment c\nend_header\n0 0 0 1 0 0\n0 1 0 3 0 1 2\n"), "accepted");
  // "-1" is 4294967295 indices to OpenMesh's unsigned count, read far past the end.
  EXPECT_EQ(plyError(head + "end_header\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n"),
            "t.ply:13: face 0 needs a corner count, not '-1'");
  EXPECT_EQ(plyError(head + "end_header\n0 0 0\n1 1e39 0\n0 1 0\n3 0 1 2\n"),
            "t.ply:11: '1e39' is not a number OpenMesh can read (it reads y as float32)");
  EXPECT_EQ(plyError(head + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
            "t.ply:13: vertex index 7 is out of range (3 vertices)");
  EXPECT_EQ(plyError(head + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n"),
            "t.ply: truncated PLY: the header declares 1 face elements, the file ends in face 0");
}

}  // namespace
}  // namespace fcd::test
