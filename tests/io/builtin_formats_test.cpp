// The registry as the command line sees it: listing, choosing a writer, keeping vertex order
// from one format to another, and saying once what a format loses.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/byte_order.h"
#include "io/format_test_util.h"

namespace fcd::test {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(BuiltinFormats, EveryFormatIsListedWithItsOptions) {
  const CliResult r = runCli({"formats"});
  ASSERT_EQ(r.code, 0);
  for (const char* name : {"obj", "ply", "off", "stl", "draco", "pc2", "mdd", "glb"})
    EXPECT_NE(r.out.find(std::string("\n") + name + " "), std::string::npos) << name;
  EXPECT_NE(r.out.find("--ascii"), std::string::npos);
  EXPECT_NE(r.out.find("--draco-bits"), std::string::npos);
  EXPECT_NE(r.out.find("--draco-speed"), std::string::npos);
  const FormatRegistry registry = builtinFormats();
  for (const FormatDescriptor& f : registry.all()) {
    EXPECT_TRUE(f.canWrite()) << f.name;
    EXPECT_EQ(registry.forPath("x." + f.extensions.front()), &f);
  }
  EXPECT_FALSE(registry.byName("pc2")->canRead());
  EXPECT_TRUE(registry.byName("draco")->canRead());
}

TEST(BuiltinFormats, TheNamePatternsExtensionChoosesTheWriter) {
  ScratchDir dir("ext");
  const CliResult r = runCli({"deform", testdata("anim/taper.json"), testdata("meshes/cube.obj"),
                              "-o", dir.str(), "--frames", "1-2", "--name", "{stem}_{frame}.ply"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(listDir(dir.path()),
            (std::vector<std::string>{"cube.ply.manifest.json", "cube_1.ply", "cube_2.ply"}));
  EXPECT_EQ(readText(dir / "cube_1.ply").rfind("ply\nformat binary_little_endian", 0), 0u);
  const CliResult ascii =
      runCli({"deform", testdata("anim/taper.json"), testdata("meshes/cube.obj"), "-o", dir.str(),
              "--frames", "1", "--format", "ply", "--ascii", "--overwrite"});
  ASSERT_EQ(ascii.code, 0) << ascii.err;
  EXPECT_EQ(readText(dir / "cube.0001.ply").rfind("ply\nformat ascii", 0), 0u);
}

// Done means: a point cache made from a PLY rest mesh lines up with that PLY, vertex by vertex.
TEST(BuiltinFormats, APointCacheFromAPlyInputLinesUpWithThePly) {
  ScratchDir dir("order");
  const Mesh spot = loadTestMesh("spot.obj");
  ASSERT_EQ(runCli({"deform", testdata("anim/taper.json"), testdata("meshes/spot.obj"), "-o",
                    dir.str(), "--frames", "1", "--format", "ply", "--name", "rest.ply"})
                .code,
            0);
  const CliResult pc2 = runCli({"deform", testdata("anim/taper_twist.json"), dir / "rest.ply", "-o",
                                dir.str(), "--format", "pc2", "--frames", "1-48"});
  ASSERT_EQ(pc2.code, 0) << pc2.err;
  const CliResult obj =
      runCli({"deform", testdata("anim/taper_twist.json"), testdata("meshes/spot.obj"), "-o",
              dir.str(), "--frames", "30", "--precision", "9"});
  ASSERT_EQ(obj.code, 0) << obj.err;
  const std::string cache = readText(dir / "rest.pc2");
  const size_t points = readU32(&cache[16]);
  ASSERT_EQ(points, spot.positions.size());
  // Frame 30 from the PLY (float32 rest positions) against frame 30 from the OBJ: same vertex,
  // same place, up to the rest mesh's float32 rounding carried through the deformation.
  const std::vector<Vec3> from_obj = objPositions(dir / "spot.0030.obj");
  const size_t at = 32 + 12 * points * 29;
  for (size_t i = 0; i < points; ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(readF32(&cache[at + 12 * i + 4 * static_cast<size_t>(k)]), from_obj[i][k], 2e-6)
          << "vertex " << i;
}

TEST(BuiltinFormats, WhatAFormatCannotCarryIsSaidOnce) {
  ScratchDir dir("loss");
  const CliResult r = runCli({"deform", testdata("anim/taper.json"), testdata("meshes/spot.obj"),
                              "-o", dir.str(), "--frames", "1-3", "--format", "stl"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count(r.err, "stl output: vertices are not shared"), 1u) << r.err;
  EXPECT_EQ(count(r.err, "stl output: texture coordinates are not carried"), 1u) << r.err;
  // A point cache plays on the rest mesh, which keeps its texture coordinates.
  const CliResult pc2 = runCli({"deform", testdata("anim/taper.json"), testdata("meshes/spot.obj"),
                                "-o", dir.str(), "--frames", "1-3", "--format", "pc2"});
  ASSERT_EQ(pc2.code, 0) << pc2.err;
  EXPECT_EQ(pc2.err.find("texture"), std::string::npos) << pc2.err;
}

// fuze.obj has one normal per vertex, listed in face order (so its slots are not in vertex
// order): nothing is lost writing one per vertex. A cube with a normal per face is all hard
// edges: each vertex has three.
TEST(BuiltinFormats, CornerNormalsAreWarnedAboutOnlyWhenTheyDiffer) {
  ScratchDir dir("corner-normals");
  const std::string cube =
      "v 0 2 2\nv 0 0 2\nv 2 0 2\nv 2 2 2\nv 0 2 0\nv 0 0 0\nv 2 0 0\nv 2 2 0\n"
      "vn 0 0 1\nvn 0 0 -1\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\nvn 0 -1 0\n"
      "f 1//1 2//1 3//1 4//1\nf 8//2 7//2 6//2 5//2\nf 4//3 3//3 7//3 8//3\n"
      "f 5//4 1//4 4//4 8//4\nf 5//5 6//5 2//5 1//5\nf 2//6 6//6 7//6 3//6\n";
  writeBytes(dir / "hard.obj", cube);
  for (const char* format : {"ply", "off", "draco"}) {
    const CliResult smooth =
        runCli({"deform", testdata("anim/taper.json"), testdata("meshes/fuze.obj"), "-o", dir.str(),
                "--frames", "1", "--format", format});
    ASSERT_EQ(smooth.code, 0) << smooth.err;
    EXPECT_EQ(smooth.err.find("normals"), std::string::npos) << format << ": " << smooth.err;
    const CliResult hard = runCli({"deform", testdata("anim/taper.json"), dir / "hard.obj", "-o",
                                   dir.str(), "--frames", "1", "--format", format});
    ASSERT_EQ(hard.code, 0) << hard.err;
    EXPECT_EQ(count(hard.err, std::string(format) + " output: face-corner normals are not carried"),
              1u)
        << hard.err;
  }
}

TEST(BuiltinFormats, ABrokenInputMeshIsOneLineAndExit65) {
  ScratchDir dir("bad");
  writeBytes(dir / "cut.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n");
  const CliResult r =
      runCli({"deform", testdata("anim/taper.json"), dir / "cut.ply", "-o", dir.str()});
  EXPECT_EQ(r.code, 65);
  EXPECT_EQ(count(r.err, "\n"), 1u) << r.err;
  EXPECT_NE(r.err.find("cut.ply:1:"), std::string::npos) << r.err;
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"cut.ply"});
}

// Files written by other programs (Draco's test data) read through each reader.
TEST(BuiltinFormats, FilesFromOtherWritersAreRead) {
  const Mesh sphere = loadTestMesh("test_sphere.obj");
  const Mesh ply = loadTestMesh("test_pos_color.ply");
  EXPECT_EQ(ply.positions.size(), 114u);
  EXPECT_EQ(ply.faceCount(), 224u);
  ASSERT_EQ(ply.colors.size(), 114u);
  for (const Vec3& c : ply.colors)
    EXPECT_TRUE(c.x >= 0 && c.x <= 1 && c.y >= 0 && c.y <= 1 && c.z >= 0 && c.z <= 1);
  const Mesh stl = loadTestMesh("test_sphere.stl");  // welded back to the sphere's 114 vertices
  EXPECT_EQ(stl.positions.size(), sphere.positions.size());
  EXPECT_EQ(stl.faceCount(), sphere.faceCount());
  const Mesh drc = loadTestMesh("cube_att.drc");  // one point per distinct corner
  EXPECT_EQ(drc.positions.size(), 24u);
  EXPECT_EQ(drc.faceCount(), 12u);
  EXPECT_EQ(drc.texcoords.size(), 24u);
  EXPECT_EQ(drc.normals.size(), 24u);
  // The STL's sphere (axes swapped against the OBJ's) has every vertex on the unit sphere.
  for (const Vec3& p : stl.positions) EXPECT_NEAR(length(p), 1.0, 1e-6);
}

TEST(BuiltinFormats, DracoOptionsAreChecked) {
  ScratchDir dir("dopt");
  const CliResult r = runCli({"deform", testdata("anim/taper.json"), testdata("meshes/cube.obj"),
                              "-o", dir.str(), "--format", "draco", "--draco-bits", "31"});
  EXPECT_EQ(r.code, 2);
  const CliResult ok =
      runCli({"deform", testdata("anim/taper.json"), testdata("meshes/cube.obj"), "-o", dir.str(),
              "--format", "draco", "--draco-bits", "11", "--draco-speed", "0", "--frames", "1"});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(listDir(dir.path()),
            (std::vector<std::string>{"cube.0001.drc", "cube.draco.manifest.json"}));
}

}  // namespace
}  // namespace fcd::test
