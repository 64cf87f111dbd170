// The OBJ parser cuts the text into chunks parsed in parallel: wherever the cuts fall and
// however many threads run, the mesh and the first error (with its line) are those of one pass
// from the top.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>

#include "core/error.h"
#include "io/formats/obj/obj_parse.h"
#include "io/mesh_input.h"
#include "support/golden.h"

#include <tiny_obj_loader.h>

namespace fcd {
namespace {

// Every field of a mesh, compared.
void expectSame(const Mesh& a, const Mesh& b, const std::string& what) {
  EXPECT_EQ(a.positions, b.positions) << what;
  EXPECT_EQ(a.colors, b.colors) << what;
  EXPECT_EQ(a.texcoords, b.texcoords) << what;
  EXPECT_EQ(a.normals, b.normals) << what;
  EXPECT_EQ(a.normal_vertex, b.normal_vertex) << what;
  EXPECT_EQ(a.face_offsets, b.face_offsets) << what;
  ASSERT_EQ(a.corners.size(), b.corners.size()) << what;
  for (size_t k = 0; k < a.corners.size(); ++k) {
    EXPECT_EQ(a.corners[k].v, b.corners[k].v) << what << " corner " << k;
    EXPECT_EQ(a.corners[k].vt, b.corners[k].vt) << what << " corner " << k;
    EXPECT_EQ(a.corners[k].vn, b.corners[k].vn) << what << " corner " << k;
  }
  ASSERT_EQ(a.statements.size(), b.statements.size()) << what;
  for (size_t k = 0; k < a.statements.size(); ++k) {
    EXPECT_EQ(a.statements[k].before_face, b.statements[k].before_face) << what;
    EXPECT_EQ(a.statements[k].text, b.statements[k].text) << what;
  }
}

// A strip of |n| quads, written with every statement kind the reader knows, CRLF and LF lines,
// blanks, comments, relative and absolute indices; coordinates are multiples of 1/2 (which
// tinyobjloader's digit sums give exactly) and colours of 1/4, so that the expected mesh is
// built here without parsing.
struct Strip {
  std::string text;
  Mesh expected;
};

Strip strip(int n) {
  Strip s;
  Mesh& m = s.expected;
  s.text = "# a strip\nmtllib strip.mtl\no strip\n";
  m.statements.push_back({0, "mtllib strip.mtl"});
  m.statements.push_back({0, "o strip"});
  for (int i = 0; i <= n; ++i) {
    for (int k = 0; k < 2; ++k) {
      const Vec3 p{i * 0.5, k * 1.0, -i * 1.5};
      const Vec3 c{k * 0.25, 0.5, 1};
      const std::string x = std::to_string(p.x), y = std::to_string(p.y), z = std::to_string(p.z);
      if (i % 3 == 1) {  // coloured
        s.text += "v " + x + " " + y + "\t" + z + " " + std::to_string(c.x) + " 0.5 1\r\n";
        m.colors.resize(m.positions.size(), Vec3{1, 1, 1});
        m.colors.push_back(c);
      } else {
        s.text += "  v " + x + " " + y + " " + z + (i % 2 ? " 1\n" : "\n");
      }
      m.positions.push_back(p);
    }
    s.text += "vt " + std::to_string(i * 0.5) + "\nvn 0 0 1\n\n";
    m.texcoords.push_back({i * 0.5, 0});
    if (i == 0) continue;
    if (i % 4 == 0) {
      s.text += "g part" + std::to_string(i) + "\nl 1 2\n";
      m.statements.push_back(
          {static_cast<std::uint32_t>(m.faceCount()), "g part" + std::to_string(i)});
    }
    // Vertices a, b of this column and a - 2, b - 2 of the one before, texture coordinate and
    // normal t of this column, 1-based.
    const int a = 2 * i + 1, b = 2 * i + 2, t = i + 1;
    if (i % 2) {
      s.text += "f " + std::to_string(a - 2) + "/" + std::to_string(t - 1) + "/" +
                std::to_string(t - 1) + " " + std::to_string(a) + "/" + std::to_string(t) + "/" +
                std::to_string(t) + " " + std::to_string(b) + "//" + std::to_string(t) + " " +
                std::to_string(b - 2) + "/" + std::to_string(t - 1) + "/\n";
    } else {
      s.text += "f -4/-2/-2 -2/-1/-1 -1//-1 -3/-2/\r\n";
    }
    const std::int32_t v0 = a - 3, tv = t - 2;
    m.corners.push_back({v0, tv, tv});
    m.corners.push_back({v0 + 2, tv + 1, tv + 1});
    m.corners.push_back({v0 + 3, -1, tv + 1});
    m.corners.push_back({v0 + 1, tv, -1});
    m.face_offsets.push_back(static_cast<std::uint32_t>(m.corners.size()));
  }
  if (!m.colors.empty()) m.colors.resize(m.positions.size(), Vec3{1, 1, 1});
  m.normals.assign(static_cast<size_t>(n) + 1, Vec3{0, 0, 1});
  tieNormalsToVertices(m);
  s.text += "# no newline at the end\ns off";
  m.statements.push_back({static_cast<std::uint32_t>(m.faceCount()), "s off"});
  return s;
}

TEST(ObjParse, ChunksAnywhereGiveTheMeshOfOnePass) {
  const Strip s = strip(9);
  Diagnostics one_diag;
  const Mesh one = parseObj(s.text, "s.obj", one_diag, s.text.size() + 1);
  expectSame(one, s.expected, "one chunk");
  for (std::size_t bytes = 1; bytes < s.text.size() + 2; bytes += bytes < 64 ? 1 : 17) {
    Diagnostics diag;
    expectSame(parseObj(s.text, "s.obj", diag, bytes), one, "chunks of " + std::to_string(bytes));
    EXPECT_EQ(diag.warnings(), one_diag.warnings()) << bytes;
  }
}

TEST(ObjParse, ThreadCountDoesNotMatter) {
  const Strip s = strip(3000);  // in chunks of 97 bytes: thousands of tasks
  Diagnostics d1, d2;
  Mesh m1, m2;
  tbb::task_arena(1).execute([&] { m1 = parseObj(s.text, "s.obj", d1, 97); });
  tbb::task_arena(2).execute([&] { m2 = parseObj(s.text, "s.obj", d2, 97); });
  expectSame(m1, s.expected, "one thread");
  expectSame(m2, s.expected, "two threads");
}

std::string errorAt(const std::string& text, std::size_t bytes, std::string* message = nullptr) {
  try {
    Diagnostics diag;
    parseObj(text, "bad.obj", diag, bytes);
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.where();
  }
  return "accepted";
}

TEST(ObjParse, TheFirstErrorNamesItsLineInAnyChunk) {
  const std::string good = strip(6).text;
  const auto lines = [](const std::string& t) {
    return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n')) + 1;
  };
  // Appended after the whole strip (in the last chunks): an index past everything defined so
  // far (which counts the vertices of every earlier chunk), a relative one before the first,
  // a bad number; then two errors, of which the first wins.
  const std::string cases[] = {"\nf 1 2 15\n", "\nf 1 2 -15\n", "\nvn 0 x 1\n",
                               "\nf 1 2 15\nf 1 2 0\n", "\nv 1 2\nf 1 2 99\n"};
  for (const std::string& tail : cases) {
    const std::string text = good + tail;
    const std::string where = "bad.obj:" + std::to_string(lines(good) + 1);
    std::string first;
    ASSERT_EQ(errorAt(text, text.size() + 1, &first), where) << tail;
    for (std::size_t bytes = 1; bytes < text.size() + 2; bytes += bytes < 40 ? 1 : 23) {
      std::string message;
      EXPECT_EQ(errorAt(text, bytes, &message), where) << tail << " chunks of " << bytes;
      EXPECT_EQ(message, first) << tail << " chunks of " << bytes;
    }
  }
  // The last vertex is the 14th: f 1 2 14 is fine where 15 is not.
  EXPECT_EQ(errorAt(good + "\nf 1 2 14\n", 50), "accepted");
  // An error in the first line, with every later chunk bad too.
  EXPECT_EQ(errorAt("v 0 0\n" + good + "\nf 1 2 99\n", 7), "bad.obj:1");
}

// loadMesh maps an OBJ file and gives its pages back chunk by chunk as the reader is done
// with them: the mesh is the one read from the text in memory, and so is an error's line.
TEST(ObjParse, AMappedFileReadsLikeItsText) {
  const Strip s = strip(40000);  // several MB: several default chunks
  ASSERT_GT(s.text.size(), 3 * kObjChunkBytes);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("fcd_obj_parse_" + std::to_string(::getpid()) + ".obj"))
                               .string();
  std::ofstream(path, std::ios::binary) << s.text;
  Diagnostics d1, d2;
  expectSame(loadMesh(path, "", builtinFormats(), d1), s.expected, "mapped");
  EXPECT_EQ(
      d1.warnings(),
      std::vector<std::string>{
          path +
          ": 10000 line/point elements (l, p) are not deformed and are left out of the output"});
  std::ofstream(path, std::ios::binary) << s.text << "\nf 1 2 0\n";
  try {
    loadMesh(path, "", builtinFormats(), d2);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    const auto lines = std::count(s.text.begin(), s.text.end(), '\n') + 2;
    EXPECT_EQ(e.where(), path + ":" + std::to_string(lines));
  }
  std::filesystem::remove(path);
}

// The reader copies each chunk through MappedBytes::copy where it can and reads the bytes
// themselves where the copy fails; each pass gives every chunk back once.
TEST(ObjParse, ChunksComeFromCopiesOrTheBytesAndAreGivenBack) {
  const Strip s = strip(40000);
  std::atomic<int> copies = 0;
  std::mutex m;
  std::vector<std::pair<std::size_t, std::size_t>> released;
  const MappedBytes mapped{.copy =
                               [&](std::string_view part, char* out) {
                                 if (copies++ % 2)
                                   return false;  // every other chunk reads the bytes themselves
                                 std::memcpy(out, part.data(), part.size());
                                 return true;
                               },
                           .release =
                               [&](std::string_view part) {
                                 const std::lock_guard<std::mutex> lock(m);
                                 released.emplace_back(part.data() - s.text.data(), part.size());
                               }};
  Diagnostics diag;
  expectSame(parseObj(s.text, "s.obj", diag, 4096, mapped), s.expected, "copied");
  EXPECT_GT(copies.load(), 8);
  std::sort(released.begin(), released.end());
  ASSERT_EQ(released.size() % 2, 0u);
  std::size_t at = 0;
  for (std::size_t i = 0; i < released.size(); i += 2) {
    EXPECT_EQ(released[i], released[i + 1]) << "a chunk given back once in each pass";
    EXPECT_EQ(released[i].first, at);
    at += released[i].second;
  }
  EXPECT_EQ(at, s.text.size());
}

// Whether a coordinate or an index is accepted is what std::from_chars says of the whole token
// (the parser decides plain decimals and short integers itself, the rest with from_chars).
TEST(ObjParse, NumbersAndIndicesAreAcceptedAsFromCharsReadsThem) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  std::vector<std::string> numbers = {"0",
                                      "-0",
                                      "1.",
                                      ".5",
                                      "-.5",
                                      ".",
                                      "-",
                                      "-.",
                                      "+1",
                                      "--1",
                                      "1.2.3",
                                      "1e5",
                                      "1e400",
                                      "-1e-400",
                                      "1.5e",
                                      "0x10",
                                      "inf",
                                      "nan",
                                      "1,5",
                                      "12a",
                                      "00012.500",
                                      "5.-",
                                      std::string(64, '9'),
                                      std::string(65, '9'),
                                      std::string(309, '9'),
                                      std::string(308, '9') + ".5",
                                      "1" + std::string(70, '0') + ".",
                                      "-" + std::string(63, '1') + "." + std::string(1, '2')};
  for (const std::string& t : numbers) {
    double v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    const bool expected = r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v);
    for (const std::string& text :
         {tri + "vt " + t + " 0\nf 1 2 3\n", tri + "vn 0 " + t + " 1\nf 1 2 3\n"})
      EXPECT_EQ(errorAt(text, 1 << 20) == "accepted", expected) << t;
  }
  const std::vector<std::string> indices = {"1",
                                            "3",
                                            "4",
                                            "0",
                                            "-0",
                                            "-1",
                                            "-3",
                                            "-4",
                                            "+1",
                                            "01",
                                            "003",
                                            "1a",
                                            "",
                                            "-",
                                            "1.0",
                                            "999999999999999999",
                                            "9999999999999999999",
                                            "-999999999999999999",
                                            "99999999999999999999999",
                                            "0000000000000000000000003",
                                            "4294967297",
                                            "-4294967295"};
  for (const std::string& t : indices) {
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    const bool read = r.ec == std::errc() && r.ptr == t.data() + t.size();
    const bool expected = read && ((v >= 1 && v <= 3) || (v >= -3 && v <= -1));
    EXPECT_EQ(errorAt(tri + "f 1 2 " + t + "\n", 1 << 20) == "accepted", expected) << t;
    EXPECT_EQ(errorAt(tri + "vt 0 0\nf 1/1 2/1 3/" + t + "\n", 1 << 20) == "accepted",
              t.empty() || (read && (v == 1 || v == -1)))  // "3/" has no texture coordinate
        << t;
  }
}

// The coordinates are the ones tinyobjloader reads, to the bit, so that outputs keep their
// bytes (spot.obj's values are often half way between two printed digits).
TEST(ObjParse, CoordinatesAreTinyobjloadersToTheBit) {
  for (const char* name : {"spot.obj", "fuze.obj", "cornell_box.obj", "test_sphere.obj"}) {
    const std::string path = test::testdata(std::string("meshes/") + name);
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.mtl_search_path = "/nonexistent";
    tinyobj::ObjReader reader;
    ASSERT_TRUE(reader.ParseFromFile(path, config)) << name;
    const auto& v = reader.GetAttrib().vertices;
    const auto& vt = reader.GetAttrib().texcoords;
    Diagnostics diag;
    const Mesh m = parseObj(test::readText(path), name, diag, 4096);
    ASSERT_EQ(3 * m.positions.size(), v.size()) << name;
    for (size_t i = 0; i < m.positions.size(); ++i)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(m.positions[i][k], v[3 * i + k]) << name << " " << i;
    ASSERT_EQ(2 * m.texcoords.size(), vt.size()) << name;
    for (size_t i = 0; i < m.texcoords.size(); ++i) {
      ASSERT_EQ(m.texcoords[i].x, vt[2 * i]) << name << " " << i;
      ASSERT_EQ(m.texcoords[i].y, vt[2 * i + 1]) << name << " " << i;
    }
  }
}

}  // namespace
}  // namespace fcd
