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
#include "io/atomic_file.h"
#include "job/output_checks.h"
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

TEST(Confinement, SymlinkPlantedAtTheTemporaryNameIsNotWrittenThrough) {
  const ScratchDir root("confine");
  std::ofstream(root / "precious.txt") << "keep me";
  const std::string final_path = root / "f.obj";
  fs::create_symlink(root / "precious.txt", temporaryPathFor(final_path));
  writeFileAtomic(final_path, "new");
  EXPECT_EQ(readText(root / "precious.txt"), "keep me");
  EXPECT_EQ(readText(final_path), "new");
  EXPECT_EQ(listDir(root.path()), (std::vector<std::string>{"f.obj", "precious.txt"}));
}

// A symlinked -o folder is the user's choice: the outputs land in the folder it names, and
// nowhere else.
TEST(Confinement, SymlinkedOutputFolderWritesIntoItsTarget) {
  const ScratchDir root("confine");
  fs::create_directory(root / "real");
  fs::create_directory_symlink(root / "real", root / "link");
  const CliResult r = runCli({"deform", kTwist, kCube, "-o", root / "link", "--frames", "1-2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(listDir(root / "real"), (std::vector<std::string>{"cube.0001.obj", "cube.0002.obj", "cube.manifest.json"}));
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

TEST(Confinement, EveryOutputPathMustResolveIntoTheFolder) {
  const ScratchDir root("confine");
  std::filesystem::create_directories(root / "out");
  std::filesystem::create_directories(root / "elsewhere");
  std::filesystem::create_directory_symlink(root / "elsewhere", root / "out/sub");
  const std::string out = root / "out";
  const auto check = [&](const std::vector<std::string>& paths) {
    return kindOf([&] { checkOutputPaths(paths, out, {kCube}, false); });
  };
  EXPECT_EQ(check({out + "/a.obj", out + "/b.obj"}), ErrorKind{});
  EXPECT_EQ(check({out + "/../a.obj"}), ErrorKind::CannotCreate);
  EXPECT_EQ(check({out + "/sub/a.obj"}), ErrorKind::CannotCreate);
  EXPECT_EQ(check({out + "/.."}), ErrorKind::CannotCreate);
  EXPECT_EQ(check({out + "/a.obj", out + "/b.obj", out + "/a.obj"}), ErrorKind::Usage);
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
      "$schema", "version",       "name",       "frames",         "start",
      "end",     "step",          "fps",        "domain",         "min",
      "max",     "pivot",         "angle_unit", "rotation_order", "channels",
      "target",  "interpolation", "amplitude",  "time_curve",     "keys",
      "frame",   "curve",         "degree",     "values",         "weights",
      "knots",   "points"};
  EXPECT_EQ(keys, expected) << "a new key in the schema: make sure it cannot name a file";
  // "$schema" is for editors: a path there is never opened.
  const Animation a = parseAnimation(
      R"j({"$schema":"/nonexistent/x.json","version":1,"frames":{"start":1,"end":1},"channels":[]})j",
      "a.json");
  EXPECT_TRUE(a.channels.empty());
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
