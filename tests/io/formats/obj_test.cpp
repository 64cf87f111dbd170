// OBJ in and out: a frame written with the rest positions re-reads, with tinyobjloader directly,
// to exactly the input's topology (vertex order, v/vt/vn corners, groups, objects, materials,
// smoothing groups); bad OBJ is rejected naming file:line.
#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include <charconv>
#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "fsys/path.h"
#include "io/formats/obj/obj.h"
#include "support/golden.h"

namespace fcd {
namespace {

struct Parsed {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
};

Parsed parseWithTinyobj(const std::string& path, const std::string& mtl_dir) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.mtl_search_path = mtl_dir;
  tinyobj::ObjReader reader;
  EXPECT_TRUE(reader.ParseFromFile(path, config)) << path << ": " << reader.Error();
  return {reader.GetAttrib(), reader.GetShapes(), reader.GetMaterials()};
}

// The file's faces and grouping statements in order: its topology as text. Face corners are
// reduced to resolved v/vt indices (relative indices made absolute; vn slots are renumbered).
std::vector<std::string> skeleton(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  long long nv = 0, nvt = 0;
  auto resolve = [](const std::string& t, long long count) {
    const long long i = std::stoll(t);
    return std::to_string(i < 0 ? count + i + 1 : i);
  };
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string key = line.substr(0, line.find_first_of(" \t"));
    if (key == "v") ++nv;
    if (key == "vt") ++nvt;
    if (key == "f") {
      std::istringstream toks(line);
      std::string tok, norm = "f";
      toks >> tok;
      while (toks >> tok) {
        const size_t a = tok.find('/');
        norm += " " + resolve(tok.substr(0, a), nv);
        if (a == std::string::npos) continue;
        const size_t b = tok.find('/', a + 1);
        const std::string vt = tok.substr(a + 1, b == std::string::npos ? b : b - a - 1);
        norm += "/" + (vt.empty() ? "" : resolve(vt, nvt)) + (b == std::string::npos ? "" : "/n");
      }
      out.push_back(norm);
    } else if (key == "g" || key == "o" || key == "s" || key == "usemtl" || key == "mtllib") {
      out.push_back(line);
    }
  }
  return out;
}

std::string writeFrame(const Mesh& mesh, const std::string& path, int precision) {
  const auto encoder =
      objFormat().frame_encoder(mesh, objFormat().resolve({{"precision", precision}}));
  const std::string bytes =
      encodeFrame(*encoder, FrameView{1, 1 / 24.0, mesh.positions, mesh.normals});
  std::ofstream(path, std::ios::binary) << bytes;
  return bytes;
}

void expectSameTopology(const std::string& original, const std::string& written,
                        const std::string& mtl_dir) {
  const Parsed a = parseWithTinyobj(original, mtl_dir), b = parseWithTinyobj(written, mtl_dir);
  ASSERT_EQ(a.attrib.vertices.size(), b.attrib.vertices.size());
  for (size_t i = 0; i < a.attrib.vertices.size(); ++i)
    ASSERT_NEAR(a.attrib.vertices[i], b.attrib.vertices[i], 1e-11) << "coordinate " << i;
  // tinyobjloader's number parser is not correctly rounded: allow it an ulp or two.
  ASSERT_EQ(a.attrib.texcoords.size(), b.attrib.texcoords.size());
  for (size_t i = 0; i < a.attrib.texcoords.size(); ++i)
    ASSERT_NEAR(a.attrib.texcoords[i], b.attrib.texcoords[i], 1e-15) << "texcoord " << i;
  ASSERT_EQ(a.attrib.colors.size(), b.attrib.colors.size());
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (size_t m = 0; m < a.materials.size(); ++m)
    EXPECT_EQ(a.materials[m].name, b.materials[m].name);
  for (size_t s = 0; s < a.shapes.size(); ++s) {
    const tinyobj::mesh_t &ma = a.shapes[s].mesh, &mb = b.shapes[s].mesh;
    EXPECT_EQ(a.shapes[s].name, b.shapes[s].name) << "shape " << s;
    ASSERT_EQ(ma.num_face_vertices, mb.num_face_vertices) << "shape " << s;
    EXPECT_EQ(ma.material_ids, mb.material_ids) << "shape " << s;
    EXPECT_EQ(ma.smoothing_group_ids, mb.smoothing_group_ids) << "shape " << s;
    ASSERT_EQ(ma.indices.size(), mb.indices.size());
    for (size_t k = 0; k < ma.indices.size(); ++k) {
      const tinyobj::index_t &ia = ma.indices[k], &ib = mb.indices[k];
      ASSERT_EQ(ia.vertex_index, ib.vertex_index) << "shape " << s << " corner " << k;
      ASSERT_EQ(ia.texcoord_index, ib.texcoord_index) << "shape " << s << " corner " << k;
      ASSERT_EQ(ia.normal_index < 0, ib.normal_index < 0);
      if (ia.normal_index < 0) continue;
      for (int c = 0; c < 3; ++c)  // the same normal value at every corner
        ASSERT_NEAR(a.attrib.normals[3 * ia.normal_index + c],
                    b.attrib.normals[3 * ib.normal_index + c], 1e-11);
    }
  }
  EXPECT_EQ(skeleton(test::readText(original)), skeleton(test::readText(written)));
}

TEST(Obj, RoundTripKeepsTopologyOfEveryTestMesh) {
  test::ScratchDir dir("obj");
  for (const char* name :
       {"cube.obj", "fuze.obj", "cornell_box.obj", "octagon.obj", "spot.obj", "test_sphere.obj"}) {
    SCOPED_TRACE(name);
    const std::string in = test::testdata(std::string("meshes/") + name);
    Diagnostics diag;
    const Mesh mesh = readObj(test::readText(in), name, diag);
    const std::string out = dir / name;
    writeFrame(mesh, out, 12);
    expectSameTopology(in, out, test::testdata("meshes"));
  }
}

// Every corner form, relative indices, colours, smoothing groups on and off, CRLF, a pentagon.
const char* kAllFeatures =
    "# all features\r\n"
    "mtllib cube.mtl\r\n"
    "o first\r\n"
    "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nv 0 1 0 0.5 0.5 0.5\nv 0.5 1.5 0 1 1 1\n"
    "v 0 0 1 0 0 0\nv 1 0 1 0 0 0\nv 1 1 1 0 0 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.25\n"
    "vn 0 0 1\nvn 0 0 -1\nvn 1 0 0\n"
    "g g1 shared\n"
    "usemtl red\n"
    "s 1\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
    "f 4/4 3/3 5/5\n"
    "s off\n"
    "f 1//2 -4//2 -5//2\n"
    "o second\n"
    "usemtl green\n"
    "s 2\n"
    "f 6 7 8\n"
    "g g2\n"
    "f -3/1/3 -2/2/3 -1/3/3 1/4/3 2/5/3\n";

// The fixed text (faces, texture coordinates, statements) is formatted in parallel blocks of
// many faces; the frame must read as one pass from the top writes it. A slow reference here
// writes that pass with std::to_chars and printf, for a mesh of several blocks whose statements
// sit before the first face, at and around block boundaries, several before one face and after
// the last.
std::string onePassObj(const Mesh& m) {
  std::string out;
  char buf[128];
  size_t s = 0;
  for (; s < m.statements.size() && m.statements[s].before_face == 0; ++s)
    out += m.statements[s].text + "\n";
  auto fixed = [&](const char* key, const Vec3& v) {
    std::snprintf(buf, sizeof buf, "%s %.6f %.6f %.6f\n", key, v.x, v.y, v.z);
    out += buf;
  };
  for (const Vec3& p : m.positions) fixed("v", p);
  for (const Vec2& t : m.texcoords) {
    out += "vt ";
    out.append(buf, static_cast<size_t>(std::to_chars(buf, buf + 64, t.x).ptr - buf));
    out += " ";
    out.append(buf, static_cast<size_t>(std::to_chars(buf, buf + 64, t.y).ptr - buf));
    out += "\n";
  }
  for (const Vec3& n : m.normals) fixed("vn", n);
  for (size_t f = 0; f < m.faceCount(); ++f) {
    for (; s < m.statements.size() && m.statements[s].before_face <= f; ++s)
      out += m.statements[s].text + "\n";
    out += "f";
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      const Corner& c = m.corners[k];
      out += " " + std::to_string(c.v + 1);
      if (c.vt >= 0 || c.vn >= 0) out += "/";
      if (c.vt >= 0) out += std::to_string(c.vt + 1);
      if (c.vn >= 0) out += "/" + std::to_string(c.vn + 1);
    }
    out += "\n";
  }
  for (; s < m.statements.size(); ++s) out += m.statements[s].text + "\n";
  return out;
}

TEST(Obj, ManyBlocksWriteWhatOnePassWrites) {
  Mesh m;
  const size_t nv = 150000, faces = 400000;
  for (size_t i = 0; i < nv; ++i) {  // eighths: printf and the writer agree on every digit
    m.positions.push_back({static_cast<double>(i % 977) / 8, static_cast<double>(i) / 4, 0.125});
    m.normals.push_back({0, static_cast<double>(i % 3) / 2, 1});
  }
  for (size_t i = 0; i < 140000; ++i)
    m.texcoords.push_back({static_cast<double>(i) / 140000, 1.0 / static_cast<double>(i + 3)});
  m.face_offsets = {0};
  for (size_t f = 0; f < faces; ++f) {
    const auto v = static_cast<int32_t>((f * 7919) % nv);
    const size_t n = f % 5 == 0 ? 4 : 3;
    for (size_t k = 0; k < n; ++k) {
      const auto vk = static_cast<int32_t>((static_cast<size_t>(v) + k * 13) % nv);
      const auto form = (f / 3) % 4;  // v, v/vt, v//vn, v/vt/vn
      m.corners.push_back({vk, form == 1 || form == 3 ? static_cast<int32_t>(vk % 140000) : -1,
                           form >= 2 ? vk : -1});
    }
    m.face_offsets.push_back(static_cast<uint32_t>(m.corners.size()));
  }
  for (const uint32_t before : {0u, 0u, 1u, 131071u, 131072u, 131072u, 131073u, 262143u, 262144u,
                                262145u, 393215u, 399999u, 400000u, 400000u})
    m.statements.push_back({before, "g group_" + std::to_string(m.statements.size())});

  const auto encoder = objFormat().frame_encoder(m, objFormat().resolve({{"precision", 6}}));
  const std::string frame = encodeFrame(*encoder, FrameView{1, 1 / 24.0, m.positions, m.normals});
  const size_t first_line = frame.find('\n') + 1;
  ASSERT_EQ(frame.substr(0, first_line), "# fcdeform frame 1\n");
  const std::string expected = onePassObj(m);
  ASSERT_EQ(frame.size() - first_line, expected.size());
  EXPECT_TRUE(frame.compare(first_line, std::string::npos, expected) == 0);

  // Statements out of face order (no reader makes them) are placed as the pass places them.
  std::swap(m.statements[3], m.statements[9]);
  const auto unordered = objFormat().frame_encoder(m, objFormat().resolve({{"precision", 6}}));
  const std::string frame2 =
      encodeFrame(*unordered, FrameView{1, 1 / 24.0, m.positions, m.normals});
  EXPECT_TRUE(frame2.compare(first_line, std::string::npos, onePassObj(m)) == 0);
}

// The fixed text's blocks sit side by side, each with room for its longest text: a corner is
// given as many digits as the largest index of each array it names, and no separator it cannot
// have. Every corner here takes all of that room (its indices are the largest, 10^k exactly)
// over several blocks, for each corner form alone: one byte too few would run a block into the
// next one's text.
TEST(Obj, CornersAsLongAsTheyCanBeFillTheirBlocks) {
  for (const int form : {0, 1, 2, 3}) {  // v, v/vt, v//vn, v/vt/vn
    for (const size_t n : {size_t{1}, size_t{10}, size_t{100000}}) {
      Mesh m;
      for (size_t i = 0; i < n; ++i) m.positions.push_back({0.5, 0.25, static_cast<double>(i)});
      if (form == 2 || form == 3)
        for (size_t i = 0; i < n; ++i) m.normals.push_back({0, 0, 1});
      if (form == 1 || form == 3)
        for (size_t i = 0; i < n; ++i) m.texcoords.push_back({0.5, 0.5});
      const auto last = static_cast<int32_t>(n - 1);
      m.face_offsets = {0};
      const size_t faces = n == 1 ? 10 : 300000;  // three blocks of faces for the largest
      for (size_t f = 0; f < faces; ++f) {
        for (int k = 0; k < 3; ++k)
          m.corners.push_back(
              {last, form == 1 || form == 3 ? last : -1, form == 2 || form == 3 ? last : -1});
        m.face_offsets.push_back(static_cast<uint32_t>(m.corners.size()));
      }
      const auto encoder = objFormat().frame_encoder(m, objFormat().resolve({{"precision", 6}}));
      const std::string frame =
          encodeFrame(*encoder, FrameView{1, 1 / 24.0, m.positions, m.normals});
      const size_t first_line = frame.find('\n') + 1;
      const std::string expected = onePassObj(m);
      ASSERT_EQ(frame.size() - first_line, expected.size()) << "form " << form << ", n " << n;
      EXPECT_TRUE(frame.compare(first_line, std::string::npos, expected) == 0)
          << "form " << form << ", n " << n;
    }
  }
}

TEST(Obj, RoundTripKeepsEveryCornerFormAndGrouping) {
  test::ScratchDir dir("obj-all");
  const std::string in = dir / "all.obj", out = dir / "out.obj";
  std::ofstream(in, std::ios::binary) << kAllFeatures;
  Diagnostics diag;
  const Mesh mesh = readObj(kAllFeatures, "all.obj", diag);
  EXPECT_EQ(mesh.positions.size(), 8u);
  EXPECT_EQ(mesh.faceCount(), 5u);
  EXPECT_EQ(mesh.colors.size(), 8u);
  EXPECT_EQ(mesh.corners[9].v, 3) << "relative index -5 after 8 vertices is vertex 4";
  EXPECT_EQ(mesh.texcoords.size(), 5u);
  writeFrame(mesh, out, 12);
  expectSameTopology(in, out, test::testdata("meshes"));
  const Parsed p = parseWithTinyobj(out, test::testdata("meshes"));
  EXPECT_EQ(p.attrib.colors[3], 0.0);
  EXPECT_EQ(p.attrib.colors[4], 1.0) << "vertex colours are kept";
}

TEST(Obj, NormalsAreTiedToTheirVertex) {
  Diagnostics diag;
  const Mesh m = readObj(kAllFeatures, "all.obj", diag);
  // (vertex, normal) pairs in order of first use: (1,1) (2,1) (3,1) (4,1) (1,2) (4,2) (3,2)
  // (6,3)...
  ASSERT_EQ(m.normals.size(), m.normal_vertex.size());
  for (size_t f = 0; f < m.faceCount(); ++f)
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      if (m.corners[k].vn >= 0) {
        EXPECT_EQ(m.normal_vertex[m.corners[k].vn], m.corners[k].v);
      }
    }
  EXPECT_EQ(m.normals.size(), 4u + 3u + 5u);
  EXPECT_EQ(m.normals[4], (Vec3{0, 0, -1}));
}

TEST(Obj, PrecisionIsDigitsAfterThePoint) {
  test::ScratchDir dir("obj-prec");
  Diagnostics diag;
  Mesh m = readObj("v 0.123456789 -2 1e-9\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "p.obj", diag);
  const std::string three = writeFrame(m, dir / "a.obj", 3), none = writeFrame(m, dir / "b.obj", 0);
  EXPECT_NE(three.find("\nv 0.123 -2.000 0.000\n"), std::string::npos) << three;
  EXPECT_NE(none.find("\nv 0 -2 0\n"), std::string::npos) << none;
}

TEST(Obj, RegisteredByNameAndExtension) {
  const FormatRegistry r = builtinFormats();
  ASSERT_NE(r.byName("obj"), nullptr);
  EXPECT_TRUE(r.byName("obj")->canRead());
  EXPECT_FALSE(r.byName("obj")->isSequence());
  EXPECT_EQ(r.forPath("/a/b/Mesh.OBJ"), r.byName("obj"));
  EXPECT_EQ(r.forPath("mesh.tar.obj"), r.byName("obj"));
  EXPECT_EQ(r.forPath("mesh"), nullptr);
  EXPECT_EQ(r.forPath("mesh.xyz"), nullptr);
  EXPECT_EQ(extensionOf("dir.v2/mesh"), "");
}

Error readError(const std::string& text) {
  try {
    Diagnostics diag;
    readObj(text, "bad.obj", diag);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return Error(ErrorKind::Usage, "", "");
}

TEST(Obj, BadFilesNameFileAndLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {tri + "f 1 2 4\n", "bad.obj:4"},              // vertex index out of range
      {tri + "f 1 2 0\n", "bad.obj:4"},              // index 0 does not exist
      {tri + "f 1 2 -4\n", "bad.obj:4"},             // relative index before the first vertex
      {tri + "f 1 2 3 99999999999\n", "bad.obj:4"},  // wraps in 32 bits
      {"v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "bad.obj:2"},
      {"v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n", "bad.obj:2"},
      {"v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "bad.obj:2"},
      {tri + "vn 0 0 nan\nf 1//1 2//1 3//1\n", "bad.obj:4"},
      {tri + "vt 0 0\nf 1/1 2/2 3/1\n", "bad.obj:5"},  // texcoord out of range
      {tri + "f 1//1 2//1 3//1\n", "bad.obj:4"},       // normal out of range
      {tri + "f 1 2\n", "bad.obj:4"},                  // too few corners
      {tri + "\n\n# c\nf 1 2 x\n", "bad.obj:7"},
      {tri + "f 1 2 3\r\nf 1 2\r\n", "bad.obj:5"},
  };
  for (const auto& [text, where] : cases) {
    const Error e = readError(text);
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid) << text;
    EXPECT_EQ(e.where(), where) << text << " -> " << e.what();
  }
  const Error none = readError(tri);
  EXPECT_EQ(none.where(), "bad.obj");
  EXPECT_NE(std::string(none.what()).find("no faces"), std::string::npos);
  EXPECT_EQ(readError("").where(), "bad.obj");
}

// The OBJ spec's optional weight w (tinyobjloader's cube-vertex-w-component.obj).
TEST(Obj, AVertexMayCarryAWeight) {
  Diagnostics diag;
  const Mesh m = readObj("v 0 0 0 0.1 \nv 1 0 0 1\nv 0 1 0 0.5\nf 1 2 3\n", "w.obj", diag);
  EXPECT_EQ(m.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_TRUE(m.colors.empty());
  EXPECT_EQ(readError("v 0 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").where(), "bad.obj:1");
  EXPECT_NE(std::string(readError("v 0 0 0 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").what())
                .find("a vertex needs 3 coordinates (and an optional weight, or an RGB colour)"),
            std::string::npos);
}

// tinyobjloader reads an empty field as the next corner's number ("1// 2//": normal 2); the
// fields are empty, so the corners have no normal or texture coordinate (trimesh's
// polygonfaces.obj and jacked.obj).
TEST(Obj, EmptyIndexFieldsAreAbsent) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";
  for (const char* face : {"f 1// 2// 3//", "f 1/ 2/ 3/", "f 1/1/ 2/2/ 3/3/", "f 1//1 2// 3//"}) {
    Diagnostics diag;
    const Mesh m = readObj(tri + face + "\nf 3 2 1\n", "e.obj", diag);
    ASSERT_EQ(m.faceCount(), 2u) << face;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.corners[k].v, k) << face;
    const bool vt = std::string(face).find("/1/") != std::string::npos;
    EXPECT_EQ(m.corners[1].vt, vt ? 1 : -1) << face;
    EXPECT_EQ(m.corners[1].vn, -1) << face;
    EXPECT_EQ(m.corners[3].v, 2) << face;
  }
  // Without a final newline and with CRLF lines too.
  Diagnostics diag;
  EXPECT_EQ(readObj(tri + "f 1/1/ 2/2/ 3/3/\r\nf 3/3/ 2/2/ 1/1/", "e.obj", diag).faceCount(), 2u);
}

// A colour is not geometry: one that is not a finite number (trimesh's nancolor.obj) is white,
// with one warning; coordinates must still be finite.
TEST(Obj, ColoursThatAreNotNumbersAreWhite) {
  Diagnostics diag;
  const Mesh m = readObj("v 0 0 0 0.5 0.5 0.5\nv 1 0 0 nan nan nan\nv 0 1 0 inf 0 0\nf 1 2 3\n",
                         "c.obj", diag);
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], (Vec3{0.5, 0.5, 0.5}));
  EXPECT_EQ(m.colors[1], (Vec3{1, 1, 1}));
  EXPECT_EQ(m.colors[2], (Vec3{1, 1, 1}));
  EXPECT_EQ(diag.warnings(),
            std::vector<std::string>{
                "c.obj:2: 2 vertex colours are not finite numbers; those vertices are white"});
  EXPECT_EQ(readError("v 0 0 0 red 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").where(), "bad.obj:1");
  EXPECT_EQ(readError("v nan 0 0 1 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").where(), "bad.obj:1");
}

TEST(Obj, ByteOrderMarkAndLineElements) {
  Diagnostics diag;
  const Mesh m = readObj("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2\n", "b.obj", diag);
  EXPECT_EQ(m.positions.size(), 3u) << "the first line after a BOM is kept";
  ASSERT_EQ(diag.warnings().size(), 1u);
  EXPECT_NE(diag.warnings()[0].find("l, p"), std::string::npos);
}

}  // namespace
}  // namespace fcd
