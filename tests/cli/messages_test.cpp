// The messages a new user meets (issue 16): each is one line "fcdeform: error: PLACE: WHAT
// [; HINT]" in the description's or the command line's own words. The description's schema
// errors are in testdata/bad/anim/ (tests/robustness/corpus_test.cpp); these are the ones
// that need a command line of their own.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::runCli;
using test::testdata;

test::CliResult runWithStdin(const std::vector<std::string>& args, const std::string& input) {
  std::ostringstream out, err;
  std::istringstream in(input);
  test::CliResult r;
  r.code = cli::run(args, out, err, in);
  r.out = out.str();
  r.err = err.str();
  return r;
}

void expectError(const test::CliResult& r, int code, const std::string& line) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(r.err, "fcdeform: error: " + line + "\n");
}

TEST(Messages, MisspeltSubcommandNamesTheNearest) {
  expectError(runCli({"defrom", "a.json", "m.obj", "-o", "out"}), 2,
              "defrom: no such command; did you mean 'deform'? the commands are deform, "
              "compare, validate, info, schema, formats, plot, preview");
}

TEST(Messages, MisspeltOptionNamesTheNearest) {
  expectError(runCli({"deform", testdata("anim/twist.json"), testdata("meshes/cube.obj"), "-o",
                      "out", "--frame", "1"}),
              2,
              "--frame: deform has no such option; did you mean '--frames'? see 'fcdeform "
              "deform --help'");
}

TEST(Messages, MissingOutputIsOneLine) {
  expectError(runCli({"deform", "a.json", "m.obj"}), 2,
              "deform: --output is required; see 'fcdeform deform --help'");
}

TEST(Messages, BadNormalsValueIsOneLine) {
  const auto r = runCli({"deform", "a.json", "m.obj", "-o", "out", "--normals", "smooth"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "fcdeform: error: deform: --normals: smooth not in {analytic,recompute,none}; see "
            "'fcdeform deform --help'\n");
}

TEST(Messages, HelpAndVersionStillPrint) {
  auto r = runCli({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("fcdeform ", 0), 0u) << r.out;
  r = runCli({"deform", "--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--frames"), std::string::npos);
  EXPECT_EQ(r.err, "");
}

TEST(Messages, MeshGivenAsTheDescriptionSaysSo) {
  const std::string mesh = testdata("meshes/cube.obj");
  const auto r = runCli({"deform", mesh, testdata("anim/twist.json"), "-o", "out"});
  EXPECT_EQ(r.code, 65);
  EXPECT_EQ(r.err.rfind("fcdeform: error: " + mesh +
                            ":1:1: invalid JSON: this looks like a "
                            "mesh: is this the mesh? the description comes first",
                        0),
            0u)
      << r.err;
}

TEST(Messages, DescriptionFromStdin) {
  test::ScratchDir out("msg-stdin");
  const std::string twist = test::readText(testdata("anim/twist.json"));
  auto r = runWithStdin(
      {"deform", "-", testdata("meshes/cube.obj"), "-o", out.str(), "--frames", "2"}, twist);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::listDir(out.path()).size(), 3u);  // the frame, its material, the manifest
  r = runWithStdin({"validate", "-"}, twist);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("-: ok: 1 channels", 0), 0u) << r.out;
  r = runWithStdin({"validate", "-"},
                   "{\"version\": 1, \"frames\": {\"start\": 1}, \"channels\": []}");
  expectError(r, 65, "<stdin>: /frames: missing \"end\" (required here: \"start\", \"end\")");
}

TEST(Messages, DescriptionAndMeshBothFromStdinIsAUsageError) {
  expectError(runWithStdin({"deform", "-", "-", "-o", "out", "--input-format", "obj"}, ""), 2,
              "-: standard input can hold the description or the mesh, not both");
}

TEST(Messages, PlotWithNoChannelsNamesTheFile) {
  test::ScratchDir dir("msg-plot");
  const std::string anim = dir / "identity.json";
  std::ofstream(anim) << R"({"version": 1, "frames": {"start": 1, "end": 2}, "channels": []})";
  expectError(runCli({"plot", anim, "-o", dir / "p.svg"}), 65,
              anim + ": the description has no channels to plot; add one to \"channels\"");
}

TEST(Messages, VerboseKeepsTheSummaryLine) {
  test::ScratchDir out("msg-verbose");
  const auto r = runCli({"-v", "deform", testdata("anim/twist.json"), testdata("meshes/cube.obj"),
                         "-o", out.str(), "--frames", "1-2"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote 2 frames of ", 0), 0u) << r.out;
  EXPECT_NE(r.err.find("fcdeform: frame 2 written: "), std::string::npos) << r.err;
}

TEST(Messages, QuietCompareSaysNothingButTheExitCode) {
  const std::string cube = testdata("meshes/cube.obj");
  auto r = runCli({"-q", "compare", cube, cube});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  r = runCli({"compare", "-q", cube, testdata("meshes/octagon.obj")});
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.out, "");
  r = runCli({"-q", "compare", cube, testdata("meshes/nope.obj")});
  EXPECT_EQ(r.code, 66);
  EXPECT_EQ(r.err.rfind("fcdeform: error: ", 0), 0u) << "errors still print: " << r.err;
}

}  // namespace
}  // namespace fcd
