// Outputs go only into the -o folder: name patterns that would leave it are refused, symlinks
// at output or temporary names are replaced, never written through, and the description has
// no way to name a file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>

#include "anim/animation.h"
#include "anim/schema.h"
#include "core/error.h"
#include "fsys/dir.h"
#include "job/output_checks.h"
#include "job/output_names.h"
#include "support/golden.h"

namespace fcd::test {
namespace {

namespace fs = std::filesystem;

const std::string kTwist = testdata("anim/twist.json");
const std::string kCube = testdata("meshes/cube.obj");

TEST(Confinement, NamePatternsThatLeaveTheFolderAreRefused) {
  const ScratchDir root("confine");
  fs::create_directory(root / "out");
  const std::string out = root / "out";
  for (const std::string& pattern : std::vector<std::string>{
           "../{stem}.{frame}.obj", "/tmp/{stem}.{frame}.obj", "sub/{stem}.{frame}.obj", "..", ".",
           "{stem}\\..\\x{frame}.obj", std::string("a\0b{frame}.obj", 14)}) {
    const CliResult r = runCli({"deform", kTwist, kCube, "-o", out, "--name", pattern});
    EXPECT_EQ(r.code, 2) << pattern << ": " << r.err;
    EXPECT_NE(r.err.find("fcdeform: error: --name "), std::string::npos) << r.err;
  }
  EXPECT_EQ(listDir(root.path()), (std::vector<std::string>{"out"}));
  EXPECT_TRUE(listDir(out).empty());
}

TEST(Confinement, ExistingSymlinkAtAnOutputNameIsReplacedNotFollowed) {
  const ScratchDir root("confine");
  fs::create_directory(root / "out");
  std::ofstream(root / "precious.obj") << "keep me";
  fs::create_symlink(root / "precious.obj", root / "out/cube.0002.obj");
  const CliResult r =
      runCli({"deform", kTwist, kCube, "-o", root / "out", "--frames", "2", "--overwrite"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readText(root / "precious.obj"), "keep me");
  EXPECT_FALSE(fs::is_symlink(root / "out/cube.0002.obj"));
  EXPECT_EQ(objPositions(root / "out/cube.0002.obj").size(), 8u);
}

// Issue 11 (6): a symlink planted at .NAME.pc2.partial made the run write the cache outside
// the folder and leave the final name a symlink to it. Every name a run creates is opened
// relative to the folder without following symlinks.
TEST(Confinement, SymlinksPlantedAtEveryNameARunCreatesAreNotFollowed) {
  const ScratchDir root("confine");
  fs::create_directory(root / "out");
  for (const char* name : {"partial", "journal", "manifest"})
    std::ofstream(root / name) << "keep me";
  fs::create_symlink(root / "partial", root / "out/.cube.pc2.partial");
  fs::create_symlink(root / "journal", root / "out/.cube.pc2.journal");
  const CliResult r =
      runCli({"deform", kTwist, kCube, "-o", root / "out", "--frames", "1-3", "--format", "pc2"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"partial", "journal", "manifest"})
    EXPECT_EQ(readText(root / name), "keep me") << name;
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(root / "out/cube.pc2")));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(root / "out/cube.pc2.manifest.json")));
  EXPECT_EQ(listDir(root / "out"),
            (std::vector<std::string>{"cube.pc2", "cube.pc2.manifest.json"}));
  // A symlink at the manifest's name is replaced, not written through.
  fs::create_directory(root / "out2");
  fs::create_symlink(root / "manifest", root / "out2/cube.obj.manifest.json");
  const CliResult r2 = runCli({"deform", kTwist, kCube, "-o", root / "out2", "--frames", "1"});
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(readText(root / "manifest"), "keep me");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(root / "out2/cube.obj.manifest.json")));
}

// A symlinked -o folder is the user's choice: the outputs land in the folder it names, and
// nowhere else.
TEST(Confinement, SymlinkedOutputFolderWritesIntoItsTarget) {
  const ScratchDir root("confine");
  fs::create_directory(root / "real");
  fs::create_directory_symlink(root / "real", root / "link");
  const CliResult r = runCli({"deform", kTwist, kCube, "-o", root / "link", "--frames", "1-2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(listDir(root / "real"),
            (std::vector<std::string>{"cube.0001.obj", "cube.0002.obj", "cube.mtl",
                                      "cube.obj.manifest.json"}));
  EXPECT_EQ(listDir(root.path()), (std::vector<std::string>{"link", "real"}));
}

ErrorKind kindOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.kind();
  }
  return ErrorKind{};
}

TEST(Confinement, OutputNamesMayNotRepeatReplaceAnInputOrANonFile) {
  const ScratchDir root("confine");
  fs::create_directories(root / "out/taken");
  fs::create_hard_link(kCube, root / "out/linked.obj");
  const Dir dir(root / "out");
  const auto check = [&](const std::vector<std::string>& names) {
    return kindOf([&] { checkOutputNames(dir, names, {kCube}); });
  };
  EXPECT_EQ(check({"a.obj", "b.obj"}), ErrorKind{});
  EXPECT_EQ(check({"a.obj", "b.obj", "a.obj"}), ErrorKind::Usage);
  EXPECT_EQ(check({"linked.obj"}), ErrorKind::CannotCreate);
  EXPECT_EQ(check({"taken"}), ErrorKind::CannotCreate);
  // Names come from --name, which must expand to a plain name inside the folder.
  for (const char* pattern : {"../{frame}.obj", "sub/{frame}.obj", ".."})
    EXPECT_EQ(kindOf([&] { checkNamePattern(pattern); }), ErrorKind::Usage) << pattern;
}

void collectKeys(const nlohmann::json& j, std::set<std::string>& keys) {
  if (j.is_object()) {
    if (j.contains("properties"))
      for (const auto& [name, sub] : j["properties"].items()) keys.insert(name);
    for (const auto& [name, sub] : j.items()) collectKeys(sub, keys);
  } else if (j.is_array()) {
    for (const auto& sub : j) collectKeys(sub, keys);
  }
}

TEST(Confinement, TheDescriptionCannotNameFiles) {
  std::set<std::string> keys;
  collectKeys(nlohmann::json::parse(animationSchemaText()), keys);
  const std::set<std::string> expected = {
      "$schema", "version", "name", "frames", "start", "end", "step", "fps", "domain", "min", "max",
      "pivot", "angle_unit", "rotation_order", "channels", "target", "interpolation", "amplitude",
      "time_curve", "keys", "frame", "curve", "degree", "values", "weights", "knots", "points",
      // version 2: numbers, words and lists of deformers; none is a path
      "deformers", "space", "origin", "rotation", "up", "offset", "extend",
      // lattices: sizes, words and offset lists
      "lattice", "blend", "offsets"};
  EXPECT_EQ(keys, expected) << "a new key in the schema: make sure it cannot name a file";
  // "$schema" is for editors: a path there is never opened.
  const Animation a = parseAnimation(
      R"j({"$schema":"/nonexistent/x.json","version":1,"frames":{"start":1,"end":1},"channels":[]})j",
      "a.json");
  EXPECT_TRUE(a.deformers[0].channels.empty());
}

TEST(Confinement, ObjMaterialLibrariesAreNeverOpened) {
  const ScratchDir root("confine");
  std::ofstream(root / "m.obj") << "mtllib /nonexistent/evil.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                   "usemtl x\nf 1 2 3\n";
  const CliResult r = runCli({"info", root / "m.obj"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace fcd::test
