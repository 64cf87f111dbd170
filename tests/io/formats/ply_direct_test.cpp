// The direct binary PLY reader against the old path (the guard, then OpenMesh's reader), which
// stays the reference: the same mesh, value for value, the same warnings, the same errors.
#include "io/formats/ply/ply_direct.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/format_test_util.h"
#include "io/formats/ply/ply.h"
#include "io/formats/ply/ply_header.h"

namespace fcd::test {
namespace {

struct Outcome {
  bool threw = false;
  std::string error;
  Mesh mesh;
  std::vector<std::string> warnings;
};

// The format's reader, which takes the direct path where it can.
Mesh readDirect(std::string_view bytes, const std::string& label, Diagnostics& diag) {
  return readPly(bytes, label, diag);
}

template <typename Read>
Outcome outcomeOf(const std::string& bytes, Read read) {
  Outcome o;
  Diagnostics diag;
  try {
    o.mesh = read(bytes, "t.ply", diag);
  } catch (const Error& e) {
    o.threw = true;
    o.error = e.what();
  }
  o.warnings = diag.warnings();
  return o;
}

// Bit for bit: a double compared by its bytes.
template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameOutcome(const std::string& bytes, const std::string& what) {
  const Outcome fast = outcomeOf(bytes, readDirect);
  const Outcome ref = outcomeOf(bytes, readPlyThroughOpenMesh);
  ASSERT_EQ(fast.threw, ref.threw) << what << ": " << fast.error << " / " << ref.error;
  EXPECT_EQ(fast.error, ref.error) << what;
  EXPECT_EQ(fast.warnings, ref.warnings) << what;
  const Mesh &a = fast.mesh, &b = ref.mesh;
  EXPECT_TRUE(sameBytes(a.positions, b.positions)) << what;
  EXPECT_TRUE(sameBytes(a.normals, b.normals)) << what;
  EXPECT_EQ(a.normal_vertex, b.normal_vertex) << what;
  EXPECT_TRUE(sameBytes(a.texcoords, b.texcoords)) << what;
  EXPECT_TRUE(sameBytes(a.colors, b.colors)) << what;
  EXPECT_EQ(a.face_offsets, b.face_offsets) << what;
  ASSERT_EQ(a.corners.size(), b.corners.size()) << what;
  for (std::size_t k = 0; k < a.corners.size(); ++k) {
    ASSERT_EQ(a.corners[k].v, b.corners[k].v) << what << " corner " << k;
    ASSERT_EQ(a.corners[k].vt, b.corners[k].vt) << what << " corner " << k;
    ASSERT_EQ(a.corners[k].vn, b.corners[k].vn) << what << " corner " << k;
  }
  EXPECT_EQ(a.statements.size(), b.statements.size()) << what;
}

// Whether the direct reader itself takes |bytes| (rather than leaving it to the old path).
bool directTakes(const std::string& bytes) {
  PlyHeader h = parseHeader(bytes, "t.ply");
  OpenMeshInput input{".ply", h.format != "ascii", true, std::nullopt, std::nullopt};
  checkElements(h, "t.ply", input);
  checkBodySize(bytes, h, input, "t.ply");
  std::vector<std::string> warnings;
  return input.binary && readBinaryPlyDirect(bytes, h, input, "t.ply", warnings).has_value();
}

// A binary PLY put together value by value.
class PlyBytes {
 public:
  PlyBytes(bool big, const std::string& header)
      : big_(big),
        out_("ply\nformat " + std::string(big ? "binary_big_endian" : "binary_little_endian") +
             " 1.0\n" + header + "end_header\n") {}
  PlyBytes& raw(std::uint64_t v, int size) {
    for (int i = 0; i < size; ++i) {
      const int shift = 8 * (big_ ? size - 1 - i : i);
      out_ += static_cast<char>((v >> shift) & 0xff);
    }
    return *this;
  }
  PlyBytes& u8(int v) { return raw(static_cast<std::uint64_t>(v), 1); }
  PlyBytes& i16(int v) { return raw(static_cast<std::uint64_t>(v), 2); }
  PlyBytes& i32(std::int64_t v) { return raw(static_cast<std::uint64_t>(v), 4); }
  PlyBytes& f32(float v) { return raw(std::bit_cast<std::uint32_t>(v), 4); }
  PlyBytes& f64(double v) { return raw(std::bit_cast<std::uint64_t>(v), 8); }
  PlyBytes& tri(int a, int b, int c) { return u8(3).i32(a).i32(b).i32(c); }
  const std::string& str() const { return out_; }

 private:
  bool big_;
  std::string out_;
};

// The faces of a closed tetrahedron over vertices 0..3.
PlyBytes& tetrahedron(PlyBytes& p) {
  return p.tri(0, 1, 2).tri(0, 3, 1).tri(1, 3, 2).tri(2, 3, 0);
}

const char* kTetraFaces = "element face 4\nproperty list uchar int vertex_indices\n";

TEST(PlyDirect, EveryPlyInTestdataReadsAsThroughOpenMesh) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testdata(""))) {
    if (entry.path().extension() != ".ply") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    expectSameOutcome(ss.str(), entry.path().string());
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST(PlyDirect, FramesFcdeformWritesReadAsThroughOpenMesh) {
  for (const char* name : {"spot.obj", "test_sphere.obj", "cube.obj", "fuze.obj"}) {
    Mesh mesh = loadTestMesh(name);
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      mesh.colors.push_back({(i % 3) / 2.0, 0.25, static_cast<double>(i) / mesh.positions.size()});
    const std::vector<Vec3> moved = movedPositions(mesh);
    for (int ascii = 0; ascii < 2; ++ascii) {
      FormatOptions o;
      o.set("ascii", ascii);
      const std::string bytes = encodeFrame("ply", o, mesh, {1, 0, moved, mesh.normals});
      expectSameOutcome(bytes, std::string(name) + (ascii ? " ascii" : " binary"));
    }
  }
  // The closed meshes are manifold: the direct reader takes them.
  for (const char* name : {"spot.obj", "test_sphere.obj"}) {
    const Mesh mesh = loadTestMesh(name);
    EXPECT_TRUE(directTakes(encodeFrame("ply", {}, mesh, {1, 0, mesh.positions, {}}))) << name;
  }
}

TEST(PlyDirect, FacesInAnyOrderReadAsThroughOpenMesh) {
  const Mesh mesh = loadTestMesh("spot.obj");
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<std::size_t> order(mesh.faceCount());
    for (std::size_t f = 0; f < order.size(); ++f) order[f] = f;
    std::shuffle(order.begin(), order.end(), rng);
    Mesh shuffled = mesh;
    shuffled.corners.clear();
    shuffled.face_offsets = {0};
    for (std::size_t f : order) {
      for (std::uint32_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k)
        shuffled.corners.push_back(mesh.corners[k]);
      shuffled.face_offsets.push_back(static_cast<std::uint32_t>(shuffled.corners.size()));
    }
    const std::string bytes = encodeFrame("ply", {}, shuffled, {1, 0, shuffled.positions, {}});
    EXPECT_TRUE(directTakes(bytes));
    expectSameOutcome(bytes, "shuffled " + std::to_string(trial));
  }
}

TEST(PlyDirect, PropertyTypesAndNamesMapAsInOpenMesh) {
  for (const bool big : {false, true}) {
    const std::string tag = big ? " big-endian" : " little-endian";
    {  // doubles (rounded to float32), uchar colours with alpha, u/v
      PlyBytes p(big,
                 "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                 "property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
                 "property uchar green\nproperty uchar blue\nproperty uchar alpha\n"
                 "property float u\nproperty float v\n" +
                     std::string(kTetraFaces));
      for (int i = 0; i < 4; ++i)
        p.f64(0.1 * i + 1e-9)
            .f64(1.0 / 3 + i)
            .f64(-2.7 * i)
            .f32(0.5f)
            .f32(-0.25f * i)
            .f32(1)
            .u8(255 - i)
            .u8(i * 60)
            .u8(1)
            .u8(7)
            .f32(0.125f * i)
            .f32(1.0f / 3);
      tetrahedron(p);
      EXPECT_TRUE(directTakes(p.str())) << tag;
      expectSameOutcome(p.str(), "doubles" + tag);
    }
    {  // s/t, float colours, ushort and int colours past 255, diffuse_ names, repeated nx
      PlyBytes p(big,
                 "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                 "property float s\nproperty float t\nproperty float red\nproperty ushort green\n"
                 "property int diffuse_blue\nproperty float nx\nproperty float nx\n" +
                     std::string(kTetraFaces));
      for (int i = 0; i < 4; ++i)
        p.f32(i)
            .f32(i * i)
            .f32(1 - i)
            .f32(0.5f)
            .f32(-1.5f)
            .f32(0.3f * i)
            .i16(300 * i)
            .i32(-5 * i)
            .f32(2)
            .f32(3.0f * i);
      tetrahedron(p);
      EXPECT_TRUE(directTakes(p.str())) << tag;
      expectSameOutcome(p.str(), "s/t" + tag);
    }
    {  // only some components: ny alone, u alone, blue alone
      PlyBytes p(big,
                 "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                 "property float ny\nproperty float u\nproperty char blue\n" +
                     std::string(kTetraFaces));
      for (int i = 0; i < 4; ++i) p.f32(i).f32(2.0f * i).f32(i % 2).f32(-1).f32(0.75f).u8(200);
      tetrahedron(p);
      EXPECT_TRUE(directTakes(p.str())) << tag;
      expectSameOutcome(p.str(), "partial" + tag);
    }
    {  // other properties and elements, other count and index types, a quad, trailing bytes
      PlyBytes p(big,
                 "comment made by hand\nelement camera 2\nproperty float view\n"
                 "element vertex 5\nproperty float quality\nproperty float x\n"
                 "property float y\nproperty float z\nproperty uint flags\n"
                 "element face 3\nproperty uchar material\nproperty list short short "
                 "vertex_indices\nproperty list uchar float weights\n"
                 "element edge 1\nproperty list uchar int pair\n");
      p.f32(1).f32(2);
      for (int i = 0; i < 5; ++i) p.f32(9).f32(i).f32(i * 0.5f).f32(i == 4 ? 1.0f : 0.0f).i32(7);
      p.u8(1).i16(4).i16(0).i16(1).i16(2).i16(3).u8(2).f32(0).f32(1);
      p.u8(2).i16(3).i16(0).i16(3).i16(4).u8(0);
      p.u8(3).i16(3).i16(1).i16(0).i16(4).u8(1).f32(5);
      p.u8(2).i32(0).i32(1);
      const std::string with_tail = p.str() + "xyz";
      EXPECT_TRUE(directTakes(p.str())) << tag;
      expectSameOutcome(p.str(), "extras" + tag);
      expectSameOutcome(with_tail, "trailing" + tag);
      Outcome o = outcomeOf(with_tail, readDirect);
      ASSERT_EQ(o.warnings.size(), 1u) << tag;
    }
  }
}

TEST(PlyDirect, WhatOpenMeshDropsOrSplitsGoesTheOldWay) {
  const std::string header =
      "element vertex 6\nproperty float x\nproperty float y\nproperty float z\n";
  const auto withFaces = [&](const std::vector<std::vector<int>>& faces) {
    PlyBytes p(false, header + "element face " + std::to_string(faces.size()) +
                          "\nproperty list uchar int vertex_indices\n");
    for (int i = 0; i < 6; ++i) p.f32(i % 3).f32(i / 3).f32(i == 5 ? 0.0f : 1.0f * i);
    for (const auto& f : faces) {
      p.u8(static_cast<int>(f.size()));
      for (int v : f) p.i32(v);
    }
    return p.str();
  };
  const std::vector<std::vector<std::vector<int>>> cases = {
      {{0, 1, 2}, {0, 3, 4}},             // a bowtie at 0
      {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}},  // three faces on one edge
      {{0, 1, 2}, {0, 1, 3}},             // an edge used twice the same way
      {{0, 1, 1}, {0, 1, 2}},             // a repeated corner
      {{0, 1}, {0, 1, 2}},                // two corners
      {{0, 1, 2}, {3, 4, 5}, {2, 5, 1}},  // vertex 5 shares vertex 2's position
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const std::string bytes = withFaces(cases[c]);
    if (c < 5) {
      EXPECT_FALSE(directTakes(bytes)) << "case " << c;
    }
    expectSameOutcome(bytes, "case " + std::to_string(c));
  }
}

// Triangles are read in parts side by side, face i at 13 i bytes; anything else in the usual
// face element (a quad anywhere, unsigned indices, big-endian, a bad index late in the file)
// reads as through OpenMesh all the same.
TEST(PlyDirect, TrianglesAndWhatBreaksTheirFixedRecords) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::size_t faces = mesh.faceCount();
  for (const bool big : {false, true}) {
    for (const char* type : {"int", "uint"}) {
      for (int change = 0; change < 4; ++change) {
        // change 1: the last face gets a fourth corner; 2: a face in the middle does (the
        // records after it move by 4 bytes); 3: an index past the vertices near the end.
        std::vector<std::vector<int>> f;
        for (std::size_t i = 0; i < faces; ++i) {
          std::vector<int> face;
          for (std::uint32_t k = mesh.face_offsets[i]; k < mesh.face_offsets[i + 1]; ++k)
            face.push_back(mesh.corners[k].v);
          f.push_back(face);
        }
        if (change == 1) f.back().push_back(static_cast<int>(mesh.positions.size()) - 1);
        if (change == 2) f[faces / 2].push_back(f[faces / 2 + 1][0]);
        if (change == 3) f[faces - 2][1] = static_cast<int>(mesh.positions.size());
        PlyBytes p(big, "element vertex " + std::to_string(mesh.positions.size()) +
                            "\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face " +
                            std::to_string(f.size()) + "\nproperty list uchar " + type +
                            " vertex_indices\n");
        for (const Vec3& v : mesh.positions)
          p.f32(static_cast<float>(v.x)).f32(static_cast<float>(v.y)).f32(static_cast<float>(v.z));
        for (const auto& face : f) {
          p.u8(static_cast<int>(face.size()));
          for (int v : face) p.i32(v);
        }
        const std::string what =
            std::string(big ? "big " : "little ") + type + " change " + std::to_string(change);
        if (change == 0) {
          EXPECT_TRUE(directTakes(p.str())) << what;
        }
        expectSameOutcome(p.str(), what);
        expectSameOutcome(p.str() + "tail", what + " with a tail");
      }
    }
  }
}

TEST(PlyDirect, DamagedBodiesGetTheGuardsMessages) {
  const std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\n";
  const auto vertices = [&](PlyBytes& p) {
    for (int i = 0; i < 3; ++i) p.f32(i).f32(i * i).f32(1);
    return std::ref(p);
  };
  PlyBytes out_of_range(false, header), negative(false, header), past_end(false, header);
  vertices(out_of_range).get().tri(0, 1, 3);
  vertices(negative).get().tri(0, -1, 2);
  vertices(past_end).get().u8(200).i32(0).i32(1).i32(2);
  for (const PlyBytes* p : {&out_of_range, &negative, &past_end}) {
    const Outcome o = outcomeOf(p->str(), readDirect);
    EXPECT_TRUE(o.threw);
    expectSameOutcome(p->str(), o.error);
    expectSameOutcome(p->str().substr(0, p->str().size() - 3), "cut " + o.error);
  }
}

TEST(PlyDirect, TheSameMeshOnOneThreadAsOnMany) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::string bytes = encodeFrame("ply", {}, mesh, {1, 0, movedPositions(mesh), {}});
  Diagnostics d1, d2;
  const Mesh many = readPly(bytes, "t.ply", d1);
  Mesh one;
  {
    tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
    one = readPly(bytes, "t.ply", d2);
  }
  EXPECT_TRUE(sameBytes(one.positions, many.positions));
  EXPECT_EQ(one.face_offsets, many.face_offsets);
}

}  // namespace
}  // namespace fcd::test
