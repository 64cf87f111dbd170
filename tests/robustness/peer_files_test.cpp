// Valid meshes from other projects' test suites (testdata/meshes/peers/, issue 12): each loads
// with the counts, the first and last vertex and the first face its file holds, in file order,
// and deforms through the real binary. The expected values are read off the files' text (or
// make_binary_peers.py for the binary ones), not off fcdeform's output. And a file named for one
// format but holding another says what it looks like.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/diagnostics.h"
#include "core/error.h"
#include "io/format.h"
#include "io/mesh_input.h"
#include "support/golden.h"
#include "support/subprocess.h"

namespace fcd::test {
namespace {

namespace fs = std::filesystem;

struct PeerFile {
  std::string file;  // under testdata/meshes/peers/
  std::size_t vertices = 0, faces = 0;
  Vec3 first, last;
  std::vector<int> first_face;
};

void PrintTo(const PeerFile& p, std::ostream* os) {
  *os << p.file;
}

const std::vector<PeerFile>& peerFiles() {
  static const std::vector<PeerFile> files = {
      // assimp: binary PLY, CRLF header lines with trailing blanks.
      {"cube_binary_header_with_RN_newline.ply", 8, 12, {0, 0, 0}, {1, 1, 0}, {0, 1, 2}},
      // Draco: binary PLY from Rhino 6, bare-CR header lines, a material element.
      {"delim_test.ply", 8, 12, {-1, -1, -1}, {1, 1, -1}, {0, 1, 2}},
      // OpenMesh: custom scalar and list properties on vertices and faces.
      {"cube-minimal-custom_props.ply", 8, 6, {-1, -1, -1}, {-1, 1, 1}, {0, 1, 2, 3}},
      {"cube-minimal-custom_props-binary.ply", 8, 6, {-1, -1, -1}, {-1, 1, 1}, {0, 1, 2, 3}},
      // OpenMesh: elements after the faces (and bytes after those).
      {"cube-minimal-extra-elements-binary.ply", 8, 12, {-1, -1, -1}, {1, 1, -1}, {0, 1, 2}},
      // trimesh: OFF with comment lines, an inline comment and an RGBA colour per face.
      {"comments.off", 8, 6, {1.632993, 0, 1.154701}, {0, -1.632993, -1.154701}, {0, 1, 2, 3}},
      // tinyobjloader: v x y z w.
      {"cube-vertex-w-component.obj", 8, 6, {0, 2, 2}, {2, 2, 0}, {0, 1, 2, 3}},
      // trimesh: empty vt and vn fields, a trailing slash, nan colours (CRLF lines).
      {"polygonfaces.obj", 5, 1, {-500, 0, 500}, {0, 500, -500}, {0, 1, 2, 3, 4}},
      {"jacked.obj", 8, 12, {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {1, 3, 0}},
      {"nancolor.obj", 8, 12, {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {1, 3, 0}},
  };
  return files;
}

std::string peer(const std::string& file) {
  return testdata("meshes/peers/" + file);
}

// |a| and |b| list the same polygon, perhaps starting at another corner (OpenMesh may).
bool sameCycle(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  for (size_t r = 0; r < a.size(); ++r) {
    bool same = true;
    for (size_t k = 0; k < a.size() && same; ++k) same = a[k] == b[(k + r) % b.size()];
    if (same) return true;
  }
  return false;
}

class PeerMesh : public ::testing::TestWithParam<PeerFile> {};

TEST_P(PeerMesh, LoadsInFileOrder) {
  const PeerFile& p = GetParam();
  Diagnostics diag;
  Mesh m;
  try {
    m = loadMesh(peer(p.file), "", builtinFormats(), diag);
  } catch (const Error& e) {
    FAIL() << e.what();
  }
  ASSERT_EQ(m.positions.size(), p.vertices);
  ASSERT_EQ(m.faceCount(), p.faces);
  for (int k = 0; k < 3; ++k) {
    // PLY and OFF go through OpenMesh, which reads float32.
    EXPECT_NEAR(m.positions.front()[k], p.first[k], 1e-6) << "first vertex";
    EXPECT_NEAR(m.positions.back()[k], p.last[k], 1e-6) << "last vertex";
  }
  std::vector<int> face;
  for (std::uint32_t k = m.face_offsets[0]; k < m.face_offsets[1]; ++k)
    face.push_back(m.corners[k].v);
  EXPECT_TRUE(sameCycle(face, p.first_face)) << "face 0";
}

TEST_P(PeerMesh, Deforms) {
  const PeerFile& p = GetParam();
  const ScratchDir out("peer");
  const ProcessResult r =
      runFcdeform({"deform", testdata("anim/twist.json"), peer(p.file), "-o", out.str()}, 30);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(listDir(out.path()).empty());
}

std::string caseName(const ::testing::TestParamInfo<PeerFile>& info) {
  std::string name = info.param.file;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Peers, PeerMesh, ::testing::ValuesIn(peerFiles()), caseName);

// Two hand-made files that were in the bad-input corpus while the guards refused what OpenMesh
// would misread in them (a comment before a PLY's end_header, an OFF comment before the
// counts); they are valid, and OpenMesh now gets them without the comments.
TEST(QuirkMesh, CommentsWhereOpenMeshMisreadThemLoad) {
  for (const char* file : {"ply_comment_before_binary_body.ply", "off_comment_before_counts.off"}) {
    Diagnostics diag;
    const Mesh m =
        loadMesh(testdata(std::string("meshes/quirks/") + file), "", builtinFormats(), diag);
    EXPECT_EQ(m.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})) << file;
    EXPECT_EQ(m.faceCount(), 1u) << file;
  }
}

// A copy of |from| named |name|, run through deform: the one line it prints.
std::string misnamedRun(const ScratchDir& dir, const std::string& bytes, const std::string& name,
                        int& code) {
  const std::string path = dir / name;
  std::ofstream(path, std::ios::binary) << bytes;
  const ScratchDir out("misnamed-out");
  const ProcessResult r =
      runFcdeform({"deform", testdata("anim/twist.json"), path, "-o", out.str()});
  code = r.code;
  return r.err;
}

TEST(MisnamedMesh, SaysWhatTheFileLooksLike) {
  const ScratchDir dir("misnamed");
  const struct {
    std::string bytes, name, says;
  } cases[] = {
      {readText(peer("delim_test.ply")), "delim.obj",
       "looks like a PLY file; name it .ply or pass --input-format ply"},
      {readText(peer("jacked.obj")), "jacked.ply",
       "looks like an OBJ file; name it .obj or pass --input-format obj"},
      {readText(peer("comments.off")), "comments.stl",
       "looks like an OFF file; name it .off or pass --input-format off"},
      {readText(testdata("meshes/test_sphere.stl")), "sphere.off",
       "looks like an STL file; name it .stl or pass --input-format stl"},
      {readText(testdata("meshes/cube_att.drc")), "cube.ply",
       "looks like a Draco file; name it .drc or pass --input-format draco"},
      {"glTF" + std::string("\x02\0\0\0\x14\0\0\0", 8) + std::string(8, '\0'), "scene.off",
       "looks like a GLB file, which fcdeform writes but does not read"},
      {std::string("POINTCACHE2\0", 12) + std::string(20, '\0'), "cache.obj",
       "looks like a PC2 file, which fcdeform writes but does not read"},
  };
  for (const auto& c : cases) {
    int code = 0;
    const std::string err = misnamedRun(dir, c.bytes, c.name, code);
    EXPECT_EQ(code, 65) << c.name << ": " << err;
    EXPECT_EQ(linesOf(err).size(), 1u) << err;
    EXPECT_NE(err.find(c.says), std::string::npos) << c.name << ": " << err;
  }
  // --input-format names the format as the extension does.
  const std::string path = dir / "delim.obj";
  const ScratchDir out("misnamed-out");
  const ProcessResult r = runFcdeform(
      {"deform", testdata("anim/twist.json"), path, "--input-format", "ply", "-o", out.str()});
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
}  // namespace fcd::test
