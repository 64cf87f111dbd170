// An OBJ output folder holds the material libraries its frames' `mtllib` lines name: a frame
// read back by tinyobjloader from there finds its materials. The copy is confined like every
// output: a symlink planted at the library's name is never written through.
#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include "support/golden.h"

namespace fcd::test {
namespace {

namespace fs = std::filesystem;

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct Read {
  bool ok = false;
  std::string warning;
  std::vector<tinyobj::material_t> materials;
};

// tinyobjloader looks for the libraries in the frame's own folder, as a viewer would.
Read readFrame(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.mtl_search_path = fs::path(path).parent_path().string() + "/";
  tinyobj::ObjReader reader;
  Read r;
  r.ok = reader.ParseFromFile(path, config);
  r.warning = reader.Warning();
  r.materials = reader.GetMaterials();
  return r;
}

std::vector<std::string> deform(const std::string& mesh, const std::string& out,
                                std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {
      "deform", testdata("anim/taper.json"), mesh, "-o", out, "--frames", "1-2"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliResult r = runCli(args);
  EXPECT_EQ(r.code, 0) << r.err;
  return {r.err};
}

TEST(MaterialLibraries, AFrameFindsItsMaterialsBesideIt) {
  for (const auto& [mesh, library, count] :
       {std::tuple{"cube", "cube.mtl", 5u}, std::tuple{"fuze", "fuze.obj.mtl", 1u}}) {
    ScratchDir dir("mtl");
    deform(testdata(std::string("meshes/") + mesh + ".obj"), dir.str());
    EXPECT_EQ(readText(dir / library), readText(testdata(std::string("meshes/") + library)));
    const Read r = readFrame(dir / (std::string(mesh) + ".0002.obj"));
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.warning.find("MTL"), std::string::npos) << r.warning;
    EXPECT_EQ(r.materials.size(), count) << mesh;
  }
}

TEST(MaterialLibraries, OnlyTheObjWriterCopiesThem) {
  ScratchDir dir("mtl-ply");
  deform(testdata("meshes/cube.obj"), dir.str(), {"--format", "ply"});
  EXPECT_FALSE(fs::exists(dir / "cube.mtl"));
}

TEST(MaterialLibraries, TheMeshsOwnFolderIsLeftAsItIs) {
  ScratchDir dir("mtl-self");
  fs::copy_file(testdata("meshes/cube.obj"), dir / "cube.obj");
  fs::copy_file(testdata("meshes/cube.mtl"), dir / "cube.mtl");
  const std::string before = readText(dir / "cube.mtl");
  deform(dir / "cube.obj", dir.str(), {"--name", "out_{frame}.obj"});
  EXPECT_EQ(readText(dir / "cube.mtl"), before);
  EXPECT_EQ(readFrame(dir / "out_2.obj").materials.size(), 5u);
}

TEST(MaterialLibraries, ASymlinkAtTheNameIsNeverWrittenThrough) {
  ScratchDir dir("mtl-link"), elsewhere("mtl-elsewhere");
  const std::string victim = elsewhere / "victim.txt";
  writeText(victim, "keep me");
  fs::create_symlink(victim, dir / "cube.mtl");
  const std::vector<std::string> warned = deform(testdata("meshes/cube.obj"), dir.str());
  EXPECT_NE(warned.front().find("material library 'cube.mtl' is not copied"), std::string::npos)
      << warned.front();
  EXPECT_TRUE(fs::is_symlink(dir / "cube.mtl"));
  deform(testdata("meshes/cube.obj"), dir.str(), {"--overwrite"});
  EXPECT_FALSE(fs::is_symlink(dir / "cube.mtl"));
  EXPECT_EQ(readText(dir / "cube.mtl"), readText(testdata("meshes/cube.mtl")));
  EXPECT_EQ(readText(victim), "keep me");
}

TEST(MaterialLibraries, ALibraryInAnotherFolderIsAWarning) {
  ScratchDir src("mtl-src"), dir("mtl-out");
  fs::create_directory(src / "materials");
  fs::copy_file(testdata("meshes/cube.mtl"), src / "materials/cube.mtl");
  std::string obj = readText(testdata("meshes/cube.obj"));
  obj.replace(obj.find("mtllib cube.mtl"), 15, "mtllib materials/cube.mtl");
  writeText(src / "cube.obj", obj);
  const std::vector<std::string> warned = deform(src / "cube.obj", dir.str());
  EXPECT_NE(warned.front().find("'materials/cube.mtl' is not copied: only a .mtl beside the mesh"),
            std::string::npos)
      << warned.front();
  EXPECT_EQ(listDir(dir.path()),
            (std::vector<std::string>{"cube.0001.obj", "cube.0002.obj", "cube.obj.manifest.json"}));
}

}  // namespace
}  // namespace fcd::test
