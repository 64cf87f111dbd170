// `fcdeform plot` and `fcdeform preview` run in-process: exit codes, one-line errors naming
// the file or option, and no picture or temporary file left behind by a failure.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/picture_read.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::runCli;
using test::testdata;

const std::string kAnim = testdata("anim/taper_twist.json");
const std::string kMesh = testdata("meshes/spot.obj");

bool oneLine(const std::string& s) {
  return !s.empty() && s.find('\n') == s.size() - 1;
}

TEST(PictureCli, PlotWritesEachFormat) {
  test::ScratchDir dir("plot");
  for (const std::string name : {"curves.svg", "curves.png", "curves.pdf"}) {
    const auto r = runCli({"plot", kAnim, "-o", dir / name, "--frames", "12,24,36"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "wrote " + (dir / name) + ": 3 channels\n");
  }
  EXPECT_EQ(test::listDir(dir.path()),
            (std::vector<std::string>{"curves.pdf", "curves.png", "curves.svg"}));
  const test::Image img = test::readPng(test::readText(dir / "curves.png"));
  EXPECT_EQ(img.width, 1440);
  EXPECT_EQ(img.height, 320);
  std::string error;
  test::parseXml(test::readText(dir / "curves.svg"), error);
  EXPECT_EQ(error, "");
}

TEST(PictureCli, PreviewWritesThePngOfTheRequestedSize) {
  test::ScratchDir dir("preview");
  const auto r = runCli({"preview", kAnim, kMesh, "-o", dir / "sheet.png", "--frames", "1,12,24,48",
                         "--view", "iso", "--size", "1200x300"});
  ASSERT_EQ(r.code, 0) << r.err;
  const test::Image img = test::readPng(test::readText(dir / "sheet.png"));
  EXPECT_EQ(img.width, 1200);
  EXPECT_EQ(img.height, 300);
  EXPECT_EQ(test::listDir(dir.path()), (std::vector<std::string>{"sheet.png"}));
}

// Golden-file material: two runs make the same bytes (preview with any --threads).
TEST(PictureCli, RunsAreRepeatable) {
  test::ScratchDir dir("repeat");
  for (const std::string name : {"a.svg", "b.svg", "a.png", "b.png"}) {
    const auto r = runCli({"plot", kAnim, "-o", dir / name, "--frames", "12,24,36"});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(test::readText(dir / "a.svg"), test::readText(dir / "b.svg"));
  EXPECT_EQ(test::readText(dir / "a.png"), test::readText(dir / "b.png"));
  for (const std::string threads : {"1", "2", "0"}) {
    const auto r =
        runCli({"preview", kAnim, kMesh, "-o", dir / ("sheet" + threads + ".png"), "--frames",
                "1,24,48", "--view", "iso", "--show-domain", "--threads", threads});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(test::readText(dir / "sheet1.png"), test::readText(dir / "sheet2.png"));
  EXPECT_EQ(test::readText(dir / "sheet1.png"), test::readText(dir / "sheet0.png"));
  const auto plain = runCli(
      {"preview", kAnim, kMesh, "-o", dir / "plain.png", "--frames", "1,24,48", "--view", "iso"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(test::readText(dir / "plain.png"), test::readText(dir / "sheet1.png"))
      << "--show-domain draws something";
}

struct BadRun {
  std::vector<std::string> args;
  int code;
  std::string names;  // what the message must mention
};

TEST(PictureCli, BadRunsFailCleanly) {
  test::ScratchDir dir("badpic");
  const std::string out = dir / "out.png";
  const std::vector<BadRun> runs = {
      {{"plot", kAnim, "-o", dir / "out.gif"}, 2, "out.gif"},
      {{"plot", kAnim, "-o", out, "--size", "10x"}, 2, "--size"},
      {{"plot", kAnim, "-o", out, "--size", "100x100"}, 2, "--size"},
      {{"plot", kAnim, "-o", out, "--frames", "1,,2"}, 2, "--frames"},
      {{"plot", dir / "missing.json", "-o", out}, 66, "missing.json"},
      {{"plot", kAnim, "-o", dir / "no/such/folder.png"}, 73, "folder.png"},
      {{"preview", kAnim, kMesh, "-o", out, "--view", "back"}, 2, "--view"},
      {{"preview", kAnim, dir / "missing.obj", "-o", out}, 66, "missing.obj"},
      {{"preview", kAnim, kMesh, "-o", out, "--size", "0x400"}, 2, "--size"},
      {{"preview", kAnim, kMesh, "-o", dir / "sheet.tiff"}, 2, "sheet.tiff"},
      {{"preview", kAnim, kMesh, "-o", out, "--threads", "-1"}, 2, "--threads"},
  };
  for (const BadRun& run : runs) {
    const auto r = runCli(run.args);
    std::string cmd;
    for (const auto& a : run.args) cmd += a + " ";
    SCOPED_TRACE(cmd);
    EXPECT_EQ(r.code, run.code) << r.err;
    // CLI11's own parse errors (--view, --threads) add a "Run with --help" line.
    const bool cli11 = run.names == "--view" || run.names == "--threads";
    EXPECT_TRUE(cli11 || oneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find(run.names), std::string::npos) << r.err;
    EXPECT_TRUE(test::listDir(dir.path()).empty());
  }
}

TEST(PictureCli, ExistingOutputNeedsOverwrite) {
  test::ScratchDir dir("overwrite");
  const std::string out = dir / "curves.svg";
  ASSERT_EQ(runCli({"plot", kAnim, "-o", out}).code, 0);
  const std::string before = test::readText(out);
  const auto r = runCli({"plot", kAnim, "-o", out, "--frames", "24"});
  EXPECT_EQ(r.code, 73);
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(test::readText(out), before);
  EXPECT_EQ(runCli({"plot", kAnim, "-o", out, "--frames", "24", "--overwrite"}).code, 0);
  EXPECT_NE(test::readText(out), before);
  EXPECT_EQ(test::listDir(dir.path()), (std::vector<std::string>{"curves.svg"}));
}

}  // namespace
}  // namespace fcd
