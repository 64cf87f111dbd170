// The holes measured in tinyobjloader 2.0.0rc10 (issue 5): for each, the library on its own
// reports success (checked here, so the test notices if Debian's package changes), and
// fcdeform's OBJ reader refuses the file naming the line, or reads it correctly.
#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include "core/error.h"
#include "io/format.h"

namespace fcd {
namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

Mesh readObjText(const std::string& text) {
  static const FormatRegistry registry = builtinFormats();
  Diagnostics diag;
  return registry.byName("obj")->read(text, "t.obj", diag);
}

// What tinyobjloader alone makes of |text|.
struct TinyResult {
  bool ok = false;
  std::vector<double> vertices;
  std::vector<int> indices;
};
TinyResult tinyobjRead(const std::string& text) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  tinyobj::ObjReader reader;
  TinyResult r;
  r.ok = reader.ParseFromString(text, "", config);
  r.vertices = reader.GetAttrib().vertices;
  for (const auto& s : reader.GetShapes())
    for (const auto& i : s.mesh.indices) r.indices.push_back(i.vertex_index);
  return r;
}

// The reader's error for |text|, or "" when it read it.
std::string errorFor(const std::string& text, ErrorKind* kind = nullptr) {
  try {
    readObjText(text);
  } catch (const Error& e) {
    if (kind) *kind = e.kind();
    return e.what();
  }
  return "";
}

TEST(ObjReaderHoles, IndexPastTheVertexArray) {
  const std::string text = kTriangle + "f 1 2 4\n";
  const TinyResult tiny = tinyobjRead(text);
  EXPECT_TRUE(tiny.ok);
  EXPECT_EQ(tiny.indices, (std::vector<int>{0, 1, 3}));  // index 3 of 3 vertices
  ErrorKind kind{};
  EXPECT_EQ(errorFor(text, &kind), "t.obj:4: vertex index 4 is out of range (3 defined so far)");
  EXPECT_EQ(kind, ErrorKind::DataInvalid);
}

TEST(ObjReaderHoles, HugeIndexDoesNotWrapAround) {
  const std::string text = kTriangle + "f 1 2 4294967299\n";
  const TinyResult tiny = tinyobjRead(text);
  EXPECT_TRUE(tiny.ok);
  EXPECT_EQ(tiny.indices, (std::vector<int>{0, 1, 2}));  // 4294967299 - 1 wrapped to 2
  EXPECT_EQ(errorFor(text), "t.obj:4: vertex index 4294967299 is out of range (3 defined so far)");
  EXPECT_NE(
      errorFor(kTriangle + "f 1 2 99999999999999999999999\n").find("t.obj:4: bad vertex index"),
      std::string::npos);
}

TEST(ObjReaderHoles, NanInfAndWordsAreNotZero) {
  const TinyResult tiny = tinyobjRead("v nan inf zero\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_TRUE(tiny.ok);
  EXPECT_EQ(tiny.vertices[0], 0.0);  // nan read as 0, silently
  EXPECT_EQ(errorFor("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
            "t.obj:2: 'nan' is not a finite number");
  EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"),
            "t.obj:3: 'inf' is not a finite number");
  EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 -INF\nf 1 2 3\n"),
            "t.obj:3: '-INF' is not a finite number");
  EXPECT_EQ(errorFor("v zero 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "t.obj:1: 'zero' is not a finite number");
  EXPECT_EQ(errorFor("v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "t.obj:1: '1e999' is not a finite number");
  EXPECT_EQ(errorFor(kTriangle + "vt 0.5 nan\nf 1/1 2/1 3/1\n"),
            "t.obj:4: 'nan' is not a finite number");
  EXPECT_EQ(errorFor(kTriangle + "vn 0 0 1x\nf 1//1 2//1 3//1\n"),
            "t.obj:4: '1x' is not a finite number");
}

TEST(ObjReaderHoles, RelativeIndexBeforeAnyVertex) {
  const std::string text = "f -1 -2 -3\n" + kTriangle;
  const TinyResult tiny = tinyobjRead(text);
  EXPECT_TRUE(tiny.ok);
  EXPECT_EQ(tiny.indices, (std::vector<int>{-1, -2, -3}));
  EXPECT_EQ(errorFor(text), "t.obj:1: vertex index -1 is out of range (0 defined so far)");
  // Relative indices count back from the last vertex read so far.
  const Mesh m = readObjText(kTriangle + "f -3 -2 -1\nv 5 5 5\nf -4 -1 -2\n");
  ASSERT_EQ(m.corners.size(), 6u);
  EXPECT_EQ(m.corners[0].v, 0);
  EXPECT_EQ(m.corners[2].v, 2);
  EXPECT_EQ(m.corners[3].v, 0);
  EXPECT_EQ(m.corners[4].v, 3);
  EXPECT_EQ(m.corners[5].v, 2);
}

TEST(ObjReaderHoles, ByteOrderMarkKeepsTheFirstLine) {
  const std::string text = "\xEF\xBB\xBFv 5 6 7\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const TinyResult tiny = tinyobjRead(text);
  EXPECT_EQ(tiny.vertices.size(), 6u);  // the first vertex is lost
  const Mesh m = readObjText(text);
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[0].x, 5.0);
  EXPECT_EQ(m.positions[0].z, 7.0);
}

TEST(ObjReaderHoles, EmptyAndFacelessFilesAreRefused) {
  EXPECT_TRUE(tinyobjRead("").ok);
  EXPECT_EQ(errorFor(""), "t.obj: the mesh has no vertices");
  EXPECT_EQ(errorFor("\xEF\xBB\xBF"), "t.obj: the mesh has no vertices");
  EXPECT_EQ(errorFor("# only a comment\n\n"), "t.obj: the mesh has no vertices");
  EXPECT_EQ(errorFor(kTriangle), "t.obj: the mesh has no faces");
}

TEST(ObjReaderHoles, TextureAndNormalIndicesAreChecked) {
  EXPECT_EQ(errorFor(kTriangle + "vt 0 0\nf 1/1 2/2 3/1\n"),
            "t.obj:5: texture coordinate index 2 is out of range (1 defined so far)");
  EXPECT_EQ(errorFor(kTriangle + "vn 0 0 1\nf 1//1 2//1 3//-2\n"),
            "t.obj:5: normal index -2 is out of range (1 defined so far)");
  EXPECT_EQ(errorFor(kTriangle + "f 1 2\n"), "t.obj:4: a face needs at least 3 corners");
  EXPECT_EQ(errorFor(kTriangle + "f 0 1 2\n"),
            "t.obj:4: vertex index 0 is out of range (3 defined so far)");
}

TEST(ObjReaderHoles, CoordinatesBeyondTheLimitAreRefused) {
  EXPECT_EQ(errorFor("v 0 0 0\nv 0 2e15 0\nv 0 0 1\nf 1 2 3\n"),
            "t.obj: vertex 2 has a coordinate beyond 1e15 in magnitude");
  EXPECT_EQ(errorFor("v 0 0 0\nv 0 1e15 0\nv 0 0 1\nf 1 2 3\n"), "");
}

}  // namespace
}  // namespace fcd
