// The program run in-process: deform writes the expected files; bad descriptions and meshes
// (testdata/bad/) give the documented exit code, one stderr line naming the file and the place,
// and leave nothing in the output folder; command-line errors are 2; --help and --version 0.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/golden.h"

namespace fcd {
namespace {

namespace fs = std::filesystem;
using test::runCli;
using test::testdata;

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

int count(const std::string& text, const std::string& prefix) {
  int n = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST(Cli, DeformWritesOneObjPerFrame) {
  test::ScratchDir out("cli");
  const auto r = runCli(
      {"deform", testdata("anim/taper_twist.json"), testdata("meshes/cube.obj"), "-o", out.str()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("wrote 48 frames"), std::string::npos) << r.out;
  const auto names = test::listDir(out.path());
  ASSERT_EQ(names.size(), 50u);  // 48 frames, the material library they name, the manifest
  EXPECT_EQ(names[48], "cube.mtl");
  EXPECT_EQ(names.back(), "cube.obj.manifest.json");
  for (int f = 1; f <= 48; ++f) {
    char want[32];
    std::snprintf(want, sizeof want, "cube.%04d.obj", f);
    EXPECT_EQ(names[f - 1], want);
  }
  // Frame 1 is the rest pose (every key curve at frame 1 is the identity).
  const auto rest = test::objPositions(testdata("meshes/cube.obj"));
  const auto first = test::objPositions(out / "cube.0001.obj");
  ASSERT_EQ(first.size(), rest.size());
  for (size_t i = 0; i < rest.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(first[i][k], rest[i][k], 1e-6);
}

TEST(Cli, EveryExampleDeformsEveryMesh) {
  for (const auto& e : fs::directory_iterator(testdata("anim"))) {
    if (e.path().extension() != ".json") continue;
    for (const char* mesh : {"cube.obj", "octagon.obj", "test_sphere.obj"}) {
      test::ScratchDir out("cli-ex");
      const auto r = runCli({"deform", e.path().string(), testdata(std::string("meshes/") + mesh),
                             "-o", out.str(), "--frames", "1-48x16"});
      EXPECT_EQ(r.code, 0) << e.path() << " " << mesh << ": " << r.err;
      // Three frames and the manifest, and cube.obj's material library (the sphere's is missing
      // from testdata, the octagon names none).
      EXPECT_EQ(test::listDir(out.path()).size(), std::string(mesh) == "cube.obj" ? 5u : 4u);
      EXPECT_EQ(runCli({"validate", e.path().string()}).code, 0);
    }
  }
}

TEST(Cli, FramesNamePrecisionAndNormalsOptions) {
  test::ScratchDir out("cli-opt");
  auto r = runCli({"deform", testdata("anim/twist.json"), testdata("meshes/fuze.obj"), "-o",
                   out.str(), "--frames", "3-5", "--name", "shot_{frame}_{stem}.obj", "--precision",
                   "3", "--normals", "none"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::listDir(out.path()),
            (std::vector<std::string>{"fuze.obj.manifest.json", "fuze.obj.mtl", "shot_3_fuze.obj",
                                      "shot_4_fuze.obj", "shot_5_fuze.obj"}));
  const std::string text = test::readText(out / "shot_4_fuze.obj");
  EXPECT_EQ(count(text, "vn "), 0);
  EXPECT_EQ(count(text, "v "), 502);
  EXPECT_EQ(count(text, "vt "), 664);
  EXPECT_EQ(count(text, "f "), 1000);
  std::istringstream in(text.substr(text.find("\nv ") + 1));
  std::string v, x;
  in >> v >> x;
  EXPECT_EQ(x.size() - x.find('.') - 1, 3u) << "three digits after the point: " << x;

  // Other options make another job: each goes to a folder of its own.
  test::ScratchDir out2("cli-opt"), out3("cli-opt");
  r = runCli({"deform", testdata("anim/twist.json"), testdata("meshes/fuze.obj"), "-o", out2.str(),
              "--frames", "7", "--normals", "recompute"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count(test::readText(out2 / "fuze.0007.obj"), "vn "), 502) << "one per vertex";
  r = runCli({"deform", testdata("anim/twist.json"), testdata("meshes/fuze.obj"), "-o", out3.str(),
              "--frames", "8"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count(test::readText(out3 / "fuze.0008.obj"), "vn "), 502) << "analytic, per slot";
}

struct BadCase {
  std::vector<std::string> args;  // after "deform" or as given; OUT replaced by the folder
  int code;
  std::string where;  // must appear in the one stderr line
};

void expectCleanFailure(const BadCase& c) {
  test::ScratchDir out("cli-bad");
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(a == "OUT" ? out.str() : a);
  const auto r = runCli(args);
  std::string all;
  for (const auto& a : args) all += a + " ";
  EXPECT_EQ(r.code, c.code) << all << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1) << all << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("fcdeform: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(c.where), std::string::npos) << "expected '" << c.where << "' in " << r.err;
  EXPECT_TRUE(test::listDir(out.path()).empty()) << all << ": left files behind";
}

TEST(Cli, BadDescriptionsFailCleanly) {
  const std::string cube = testdata("meshes/cube.obj");
  const std::pair<const char*, const char*> cases[] = {
      {"syntax.json", "syntax.json:5:29: invalid JSON"},
      {"empty.json", "empty.json:1:1: invalid JSON"},
      {"degree.json", "degree.json: /channels/0/keys/0/curve/degree: "},
      {"unknown_key.json", "unknown_key.json: /: "},
      {"duplicate_target.json", "duplicate_target.json: /channels/1/target: "},
      {"keys_not_increasing.json", "keys_not_increasing.json: /channels/0/keys/1/frame: "},
      {"abscissas.json", "abscissas.json: /channels/0/keys/0/curve/points/2: "},
      {"knots.json", "knots.json: /channels/0/keys/0/curve/knots: "},
  };
  for (const auto& [file, where] : cases) {
    const std::string path = testdata(std::string("bad/") + file);
    expectCleanFailure({{"deform", path, cube, "-o", "OUT"}, 65, where});
    expectCleanFailure({{"validate", path}, 65, where});
  }
  const auto r = runCli({"validate", testdata("bad/unknown_key.json")});
  EXPECT_NE(r.err.find("colour"), std::string::npos) << "the unknown key is named: " << r.err;
}

TEST(Cli, BadMeshesFailCleanly) {
  const std::string anim = testdata("anim/twist.json");
  const std::pair<const char*, const char*> cases[] = {
      {"index_out_of_range.obj", "index_out_of_range.obj:5: "},
      {"nan.obj", "nan.obj:2: "},
      {"too_few_corners.obj", "too_few_corners.obj:5: "},
      {"no_faces.obj", "no_faces.obj: the mesh has no faces"},
  };
  for (const auto& [file, where] : cases) {
    const std::string path = testdata(std::string("bad/") + file);
    expectCleanFailure({{"deform", anim, path, "-o", "OUT"}, 65, where});
    expectCleanFailure({{"info", path}, 65, where});
  }
}

TEST(Cli, MissingInputsAndUnwritableOutput) {
  const std::string anim = testdata("anim/twist.json"), cube = testdata("meshes/cube.obj");
  expectCleanFailure(
      {{"deform", "/nonexistent/a.json", cube, "-o", "OUT"}, 66, "/nonexistent/a.json"});
  expectCleanFailure(
      {{"deform", anim, "/nonexistent/m.obj", "-o", "OUT"}, 66, "/nonexistent/m.obj"});
  expectCleanFailure({{"validate", "/nonexistent/a.json"}, 66, "/nonexistent/a.json"});
  expectCleanFailure({{"info", "/nonexistent/m.obj"}, 66, "/nonexistent/m.obj"});
  expectCleanFailure({{"deform", anim, testdata("anim"), "-o", "OUT"}, 2, "anim"});  // no extension
  test::ScratchDir dir("cli-dir");
  std::filesystem::create_directories(dir / "folder.obj");
  expectCleanFailure({{"deform", anim, dir / "folder.obj", "-o", "OUT"}, 66, "folder.obj"});
  expectCleanFailure({{"validate", testdata("anim")}, 66, "anim"});
  expectCleanFailure({{"deform", anim, cube, "-o", "/nonexistent/out"}, 73, "/nonexistent/out"});
  expectCleanFailure({{"deform", anim, cube, "-o", cube}, 73, cube});  // a file, not a folder
}

TEST(Cli, ExistingOutputIsKeptUnlessOverwrite) {
  test::ScratchDir out("cli-exist");
  const std::string anim = testdata("anim/twist.json"), cube = testdata("meshes/cube.obj");
  std::ofstream(out / "cube.0002.obj") << "precious\n";
  auto r = runCli({"deform", anim, cube, "-o", out.str(), "--frames", "1-3"});
  EXPECT_EQ(r.code, 73);
  EXPECT_EQ(lines(r.err), 1);
  EXPECT_NE(r.err.find("cube.0002.obj"), std::string::npos) << r.err;
  EXPECT_EQ(test::listDir(out.path()), std::vector<std::string>{"cube.0002.obj"})
      << "checked before the first frame is written";
  EXPECT_EQ(test::readText(out / "cube.0002.obj"), "precious\n");
  r = runCli({"deform", anim, cube, "-o", out.str(), "--frames", "1-3", "--overwrite"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::listDir(out.path()).size(), 5u)
      << "three frames, the material library and the manifest";
  EXPECT_NE(test::readText(out / "cube.0002.obj"), "precious\n");
}

TEST(Cli, CommandLineErrorsAreTwo) {
  const std::string anim = testdata("anim/twist.json"), cube = testdata("meshes/cube.obj");
  const std::vector<std::vector<std::string>> cases = {
      {},
      {"bogus"},
      {"deform"},
      {"deform", anim, cube},
      {"deform", anim, cube, "-o", "OUT", "--bogus"},
      {"deform", anim, cube, "-o", "OUT", "--precision", "99"},
      {"deform", anim, cube, "-o", "OUT", "--precision", "x"},
      {"deform", anim, cube, "-o", "OUT", "--normals", "sideways"},
      {"validate"},
      {"info", cube, "extra"},
  };
  for (const auto& args : cases) {
    test::ScratchDir out("cli-usage");
    std::vector<std::string> a;
    for (const auto& s : args) a.push_back(s == "OUT" ? out.str() : s);
    const auto r = runCli(a);
    std::string all;
    for (const auto& s : a) all += s + " ";
    EXPECT_EQ(r.code, 2) << all << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << all;
    EXPECT_TRUE(test::listDir(out.path()).empty());
  }
  // Library-side usage errors: one line naming the option.
  expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--frames", "9-3"}, 2, "--frames 9-3"});
  expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--frames", "a-b"}, 2, "--frames a-b"});
  expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--name", "{bogus}.obj"}, 2, "{bogus}"});
  expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--name", "../{frame}.obj"}, 2, "../"});
  expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--name", "same.obj"}, 2, "same.obj"});
  expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--format", "nope"}, 2, "nope"});
}

// Issue 11 (15) and (7): what the summary names, empty chunks, the documented default --name
// given verbatim, negative frames, and names fcdeform keeps for itself.
TEST(Cli, FarmEdgesSaySoAndNameWhatWasWritten) {
  const std::string anim = testdata("anim/twist.json"), cube = testdata("meshes/cube.obj");
  test::ScratchDir out("cli-edges");
  ASSERT_EQ(runCli({"deform", anim, cube, "-o", out.str(), "--frames", "1-6"}).code, 0);
  std::filesystem::remove(out / "cube.0003.obj");
  std::filesystem::remove(out / "cube.0005.obj");
  auto r = runCli({"deform", anim, cube, "-o", out.str(), "--frames", "1-6", "--resume"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote 2 frames (4 complete already) of 8 vertices to " + out.str() +
                       ": cube.0003.obj, cube.0005.obj\n");
  std::filesystem::remove(out / "cube.0002.obj");
  std::filesystem::remove(out / "cube.0003.obj");
  r = runCli({"deform", anim, cube, "-o", out.str(), "--frames", "1-6", "--resume"});
  EXPECT_NE(r.out.find(": cube.0002.obj .. cube.0003.obj\n"), std::string::npos) << r.out;

  test::ScratchDir empty("cli-edges");
  r = runCli({"deform", anim, cube, "-o", empty.str(), "--frames", "1-24", "--chunk", "1/30"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("chunk 1/30 of 24 frames is empty"), std::string::npos) << r.err;
  EXPECT_TRUE(test::listDir(empty.path()).empty());

  r = runCli({"deform", anim, cube, "-o", empty.str(), "--frames", "2", "--name",
              "{stem}.{frame:04}.{ext}"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(empty / "cube.0002.obj"));

  expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--frames", "-3"}, 2, "--frames"});
  test::ScratchDir negative("cli-edges");
  r = runCli({"deform", anim, cube, "-o", negative.str(), "--frames", "-3-2", "--format", "pc2"});
  EXPECT_EQ(r.code, 0) << "a point cache may start before frame 0: " << r.err;

  for (const char* name : {"{stem}.manifest.json", "{stem}.obj.manifest.json", "x{frame}.journal",
                           "{frame}.partial", ".a.tmp-{frame}"})
    expectCleanFailure({{"deform", anim, cube, "-o", "OUT", "--name", name}, 2, "--name"});
}

TEST(Cli, FlatMeshWarnsOnceAndDeforms) {
  test::ScratchDir dir("cli-flat");
  const std::string mesh = dir / "quad.obj";
  std::ofstream(mesh) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  test::ScratchDir out("cli-flat-out");
  auto r = runCli(
      {"deform", testdata("anim/taper_twist.json"), mesh, "-o", out.str(), "--frames", "48"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fcdeform: warning: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("zero extent along z"), std::string::npos) << r.err;
  const auto p = test::objPositions(out / "quad.0048.obj");
  ASSERT_EQ(p.size(), 4u);
  // w = 0 for every vertex: the curves' values at 0 (scale 1, no turn) leave the quad as it was.
  EXPECT_NEAR(p[2].x, 1.0, 1e-6);
  EXPECT_NEAR(p[2].y, 1.0, 1e-6);
  r = runCli(
      {"-q", "deform", testdata("anim/taper_twist.json"), mesh, "-o", out.str(), "--frames", "47"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "") << "--quiet drops warnings";
  r = runCli({"deform", testdata("anim/taper_twist.json"), mesh, "-o", out.str(), "--frames", "46",
              "--quiet"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "--quiet may follow the subcommand";
}

TEST(Cli, OutputBytesAreReproducible) {
  test::ScratchDir a("cli-rep-a"), b("cli-rep-b");
  for (const auto* dir : {&a, &b})
    ASSERT_EQ(runCli({"deform", testdata("anim/weighted_knots.json"), testdata("meshes/fuze.obj"),
                      "-o", dir->str(), "--frames", "1-24x23"})
                  .code,
              0);
  for (const char* name : {"fuze.0001.obj", "fuze.0024.obj"})
    EXPECT_EQ(test::readText(a / name), test::readText(b / name)) << name;
}

TEST(Cli, HelpVersionSchemaInfoFormats) {
  auto r = runCli({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("deform"), std::string::npos);
  EXPECT_NE(r.out.find("65"), std::string::npos) << "exit codes in the help";
  EXPECT_EQ(runCli({"deform", "--help"}).code, 0);
  r = runCli({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("fcdeform ", 0), 0u) << r.out;

  r = runCli({"schema"});
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out),
            nlohmann::json::parse(
                test::readText(std::string(FCD_SOURCE_DIR) + "/schemas/animation.schema.json")));
  r = runCli({"info", testdata("meshes/cube.obj")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("vertices:   8\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("faces:      6\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bbox max:   2 2 2\n"), std::string::npos) << r.out;
  r = runCli({"formats"});
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("obj"), std::string::npos);
  r = runCli({"validate", testdata("anim/taper_twist.json")});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("ok: 3 channels, 6 keys, frames 1-48"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fcd
