#include "io/formats/off/off_guard.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/format_test_util.h"
#include "io/openmesh_test_reader.h"

namespace fcd::test {
namespace {

TEST(OffFormat, FrameIsReadBackByOpenMeshWithinItsPrecision) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const std::vector<Vec3> moved = movedPositions(mesh, 2);
  FormatOptions o;
  o.set("precision", 7);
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
  FormatOptions o;
  o.set("precision", 9);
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
  FormatOptions o;
  o.set("precision", 7);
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

// The message guardOffFile gives for |bytes|, or "accepted".
std::string offError(const std::string& bytes, const std::string& label = "t.off") {
  try {
    guardOffFile(bytes, label);
    return "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid) << e.what();
    return e.what();
  }
}

TEST(OffFormat, HugeCountsAreRejectedBeforeOpenMeshSeesThem) {
  // OpenMesh 9.0 aborts trying to reserve this much.
  EXPECT_EQ(offError("OFF\n999999999999 1 0\n0 0 0\n", "big.off"),
            "big.off:2: the OFF counts line needs three whole numbers (vertices faces edges), not "
            "'999999999999'");
  EXPECT_EQ(offError("OFF\n99999999 99999999 0\n0 0 0\n", "big.off"),
            "big.off:2: the file claims 99999999 vertices but its 7 bytes cannot hold them "
            "(truncated or corrupt)");
  // "-1" is 4294967295 to OpenMesh's unsigned counts.
  EXPECT_EQ(offError("OFF\n-1 0 0\n"),
            "t.off:2: the OFF counts line needs three whole numbers (vertices faces edges), not "
            "'-1'");
}

TEST(OffFormat, HeaderChecksNameTheLine) {
  EXPECT_EQ(offError("OFF\n# a comment\n\nthree faces\n", "bad.off"),
            "bad.off:4: the OFF counts line needs three whole numbers (vertices faces edges), not "
            "'three'");
  EXPECT_EQ(offError("OFF\n\n3 1\n0 0 0\n"),
            "t.off:4: the OFF counts line needs three whole numbers (vertices faces edges), not "
            "'0'");
  EXPECT_EQ(offError("OFF\n3 1 0 4\n"),
            "t.off:2: the OFF counts line holds more than three numbers (vertices faces edges)");
  EXPECT_EQ(offError("PLY\n"),
            "t.off:1: not an OFF file (the first line must start with [ST][C][N]OFF)");
  EXPECT_EQ(offError("OFFICE\n"),
            "t.off:1: not an OFF file (the first line must start with [ST][C][N]OFF)");
  EXPECT_EQ(offError("4OFF\n1 1 0\n"), "t.off:1: only 3-dimensional OFF files are supported");
  EXPECT_EQ(offError("OFF\n"), "t.off:2: the OFF header has no vertex, face and edge counts");
}

// OpenMesh reads the counts from the line after the first, whatever the first line holds: a
// one-line file left its counts uninitialised and it reserved gigabytes (fuzz finding), and
// "OFF 3 1 0" made it read the first vertex as the counts.
TEST(OffFormat, CountsOnTheFirstLineAreRefused) {
  EXPECT_EQ(offError("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            "t.off:1: the counts must be on the line after OFF: OpenMesh ignores the rest of the "
            "first line");
  EXPECT_EQ(offError("OFF 0\v0-1 1.0000:3FF28 0"),
            "t.off:1: the counts must be on the line after OFF: OpenMesh ignores the rest of the "
            "first line");
  EXPECT_EQ(offError("OFF"),
            "t.off:1: the OFF file ends with its first line: the counts and the mesh are missing");
  EXPECT_EQ(offError("OFF junk\n3 1 0\n"),
            "t.off:1: unexpected 'junk' on the first line (OpenMesh reads only [ST][C][N]OFF and "
            "one space and BINARY there)");
  EXPECT_EQ(offError("OFF # a comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "accepted");
}

TEST(OffFormat, TheBodyIsReadAsOpenMeshReadsIt) {
  const std::string head = "OFF\n3 1 0\n";
  // A vertex is three numbers and the rest of its line (colours, comments: skipped).
  EXPECT_EQ(offError(head + "0 0 0 # a\n1 0 0 255 0 0\n0 1 0\n3 0 1 2\n"), "accepted");
  EXPECT_EQ(offError(head + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
            "t.off:4: 'nan' is not a number OpenMesh can read (it reads OFF as float32)");
  EXPECT_EQ(offError(head + "0 0 0\n1 1e39 0\n0 1 0\n3 0 1 2\n"),
            "t.off:4: '1e39' is not a number OpenMesh can read (it reads OFF as float32)");
  EXPECT_EQ(offError(head + "0 0 0\n1,0 0\n0 1 0\n3 0 1 2\n"),
            "t.off:4: '1,0' is not a number OpenMesh can read (it reads OFF as float32)");
  EXPECT_EQ(offError(head + "0 0 0\n1 0 0\n"),
            "t.off:2: the file claims 3 vertices but its 13 bytes cannot hold them (truncated or "
            "corrupt)");
  EXPECT_EQ(offError(head + "0 0 0\n1 0 0\n0 1\n3 0 1 2 3 4 5\n"),
            "t.off: truncated OFF: the header declares 1 faces, the file ends before face 0");
  // A face is a count and as many indices; it does not end at the end of its line.
  EXPECT_EQ(offError(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n2\n"), "accepted");
  EXPECT_EQ(offError(head + "0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n"),
            "t.off:6: face 0 needs a corner count, not '-1'");
  EXPECT_EQ(offError(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
            "t.off:6: vertex index 3 is out of range (3 vertices)");
  EXPECT_EQ(offError(head + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"),
            "t.off:6: truncated OFF: face 0 has 4 corners, the file ends after 3");
  // A colour may follow a face's indices in any variant (the OFF format has it so).
  EXPECT_EQ(offError("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0.5 0 0\n3 0 2 1\n"), "accepted");
  EXPECT_EQ(offError("COFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0.5 0 0\n3 0 2 1\n"), "accepted");
  // OpenMesh prints to stderr on a colour of other than 0 to 6 values.
  EXPECT_EQ(offError("COFF\n3 1 0\n0 0 0 1 2 3 4 5 6 7\n1 0 0\n0 1 0\n3 0 1 2\n"),
            "t.off:3: OpenMesh 9.0 reads the rest of this line as a colour (3 or 4 values) and "
            "cannot read '1 2 3 4 5 6 7'");
  EXPECT_EQ(offError("STCOFF\n3 1 0\n0 0 0 1\n1 0 0\n0 1 0\n3 0 1 2\n"),
            "t.off:3: OpenMesh 9.0 reads the rest of this line as a colour (3 or 4 values, after 2 "
            "texture coordinates) and cannot read '1'");
  EXPECT_EQ(offError("COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1  2  3  4\n"),
            "t.off:6: OpenMesh 9.0 reads the rest of this line as a colour (3 or 4 values) and "
            "cannot read '1  2  3  4'");
  // NOFF: six numbers a vertex; the third takes "3 0 1" from the face line, as in OpenMesh.
  EXPECT_EQ(offError("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0\n3 0 1 2\n"),
            "t.off: truncated OFF: the header declares 1 faces, the file ends before face 0");
}

std::string binaryOff(bool big_endian, const std::string& magic = "OFF BINARY");

// Comments run from '#' to the end of any line (trimesh's comments.off has them before the
// counts and after a vertex); OpenMesh skips none, so it gets the file without them, and
// without the face colours, which it would read as the next face.
TEST(OffFormat, OpenMeshIsGivenTheFileWithoutCommentsAndFaceColours) {
  const std::string file =
      "OFF # cube\n#\n# a comment\n\n3 2 0 # counts\n0 0 0\n1 0 0 # weird\n0 1 0\n"
      "# faces\n3 0 1 2 1.0 0.0 0.0 0.75 # red\n  3  0 2 1\n";
  const GuardedOff g = guardOffFile(file, "c.off");
  EXPECT_EQ(g.bytes, "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n");
  Diagnostics diag;
  const Mesh m = builtinFormats().byName("off")->read(file, "c.off", diag);
  EXPECT_EQ(m.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(m.faceCount(), 2u);
  EXPECT_TRUE(diag.warnings().empty());
  // COFF keeps its vertex colours, without the comments.
  const GuardedOff c = guardOffFile(
      "COFF\n3 1 0\n0 0 0 255 0 0 # red\n1 0 0 0 255 0\n0 1 0 0 0 255\n"
      "3 0 1 2 9 9 9\n",
      "c.off");
  EXPECT_EQ(c.bytes, "COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n");
  // Places in messages are the file's.
  EXPECT_EQ(offError("OFF\n# c\n3 1 0\n0 0 0 # c\n1 0 0\n0 1 0\n# c\n3 0 1 7 # c\n"),
            "t.off:8: vertex index 7 is out of range (3 vertices)");
  // Binary OFF goes to OpenMesh as it is.
  EXPECT_TRUE(guardOffFile(binaryOff(false), "b.off").bytes.empty());
}

TEST(OffFormat, AFaceWithHugelyManyCornersIsRefused) {
  // OpenMesh compares all pairs of a face's corners: 60000 corners took 1.5 s.
  std::string bytes = "OFF\n60000 1 0\n";
  for (int i = 0; i < 60000; ++i) bytes += "0 0 0\n";
  bytes += "60000";
  for (int i = 0; i < 60000; ++i) bytes += " " + std::to_string(i);
  bytes += "\n";
  EXPECT_EQ(offError(bytes),
            "t.off:60003: face 0 has 60000 corners: OpenMesh compares every pair of corners in a "
            "face, and the faces of this file make 1799970000 pairs, more than the limit of "
            "1073741824");
}

// Binary OFF as OpenMesh 9.0 reads it: little-endian, whatever the OFF spec says.
std::string binaryOff(bool big_endian, const std::string& magic) {
  std::string b = magic + "\n";
  for (std::uint32_t v : {3u, 1u, 0u}) appendU32(b, v, big_endian);
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) appendF32(b, x, big_endian);
  for (std::uint32_t v : {3u, 0u, 1u, 2u}) appendU32(b, v, big_endian);
  return b;
}

TEST(OffFormat, BinaryOffIsCheckedRecordByRecord) {
  EXPECT_EQ(offError(binaryOff(false)), "accepted");
  EXPECT_EQ(offError(binaryOff(true)),
            "t.off: byte 11: truncated binary OFF: 50331648 vertices and 16777216 faces need more "
            "than the 52 bytes that follow (read big-endian the counts fit: OpenMesh 9.0 reads "
            "binary OFF only little-endian, so convert the file to ASCII OFF)");
  std::string bad_index = binaryOff(false);
  bad_index[bad_index.size() - 1] = 9;  // the last index's high byte
  EXPECT_EQ(offError(bad_index),
            "t.off: byte 71: vertex index 150994946 is out of range (3 vertices)");
  EXPECT_EQ(offError(binaryOff(false) + "x"),
            "t.off: byte 75: 1 bytes follow the last face "
            "(damaged file?)");
  std::string huge_face = binaryOff(false);
  huge_face[59] = '\xff';
  EXPECT_EQ(offError(huge_face),
            "t.off: byte 59: face 0 claims 255 corners, more than the rest of the file holds");
  EXPECT_EQ(offError("OFF  BINARY\n"),
            "t.off:1: unexpected 'BINARY' on the first line (OpenMesh reads only [ST][C][N]OFF and "
            "one space and BINARY there)");
}

TEST(OffFormat, BinaryOffIsReadBackThroughOpenMesh) {
  Diagnostics diag;
  const Mesh mesh = builtinFormats().byName("off")->read(binaryOff(false), "b.off", diag);
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(mesh.faceCount(), 1u);
}

}  // namespace
}  // namespace fcd::test
