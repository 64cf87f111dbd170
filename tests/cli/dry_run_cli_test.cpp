// `fcdeform deform --dry-run`: a line per file on stdout (or a "planned" event each with
// --log-json), exit 0 and nothing written; the run's error and exit code when the run would
// fail; and --frames lists on the command line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/golden.h"

namespace fcd {
namespace {

namespace fs = std::filesystem;
using test::runCli;
using test::testdata;

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> deformArgs(const std::string& out, std::vector<std::string> more) {
  std::vector<std::string> args = {"deform", testdata("anim/twist.json"),
                                   testdata("meshes/cube.obj"), "-o", out};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(DryRunCli, PrintsALinePerFileAndWritesNothing) {
  test::ScratchDir out("cli-dry");
  auto r = runCli(deformArgs(out.str(), {"--frames", "1-3", "--dry-run"}));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto lines = linesOf(r.out);
  ASSERT_EQ(lines.size(), 4u) << r.out;
  EXPECT_EQ(lines[0], "new " + (out / "cube.0001.obj") + " frame 1: not in the folder");
  EXPECT_EQ(lines[2].rfind("new " + (out / "cube.0003.obj"), 0), 0u) << lines[2];
  EXPECT_NE(lines[3].find("would write 3 files (3 new)"), std::string::npos) << lines[3];
  EXPECT_NE(lines[3].find("nothing was written"), std::string::npos) << lines[3];
  EXPECT_TRUE(test::listDir(out.path()).empty());

  // After a run with a frame deleted and one damaged: missing, damaged, skip.
  ASSERT_EQ(runCli(deformArgs(out.str(), {"--frames", "1-3"})).code, 0);
  fs::remove(out / "cube.0001.obj");
  std::ofstream(out / "cube.0002.obj", std::ios::app) << "# extra\n";
  const auto before = test::listDir(out.path());
  r = runCli(deformArgs(out.str(), {"--frames", "1-4", "--resume", "--dry-run"}));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto resumed = linesOf(r.out);
  ASSERT_EQ(resumed.size(), 5u) << r.out;
  EXPECT_EQ(resumed[0].rfind("missing ", 0), 0u) << resumed[0];
  EXPECT_EQ(resumed[1].rfind("damaged ", 0), 0u) << resumed[1];
  EXPECT_EQ(resumed[2].rfind("skip ", 0), 0u) << resumed[2];
  EXPECT_EQ(resumed[3].rfind("new ", 0), 0u) << resumed[3];
  EXPECT_NE(resumed[4].find("would write 3 files (1 damaged, 1 missing, 1 new) and skip 1"),
            std::string::npos)
      << resumed[4];
  EXPECT_EQ(test::listDir(out.path()), before);

  // Quiet: the lines without the summary.
  std::vector<std::string> quiet = {"-q"};
  const auto args = deformArgs(out.str(), {"--frames", "1-4", "--resume", "--dry-run"});
  quiet.insert(quiet.end(), args.begin(), args.end());
  r = runCli(quiet);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(linesOf(r.out).size(), 4u) << r.out;
}

TEST(DryRunCli, TheRunsErrorAndExitCode) {
  test::ScratchDir out("cli-dry-err");
  std::ofstream(out / "cube.0002.obj") << "precious\n";
  const auto dry = runCli(deformArgs(out.str(), {"--frames", "1-3", "--dry-run"}));
  EXPECT_EQ(test::listDir(out.path()), std::vector<std::string>{"cube.0002.obj"});
  const auto run = runCli(deformArgs(out.str(), {"--frames", "1-3"}));
  EXPECT_EQ(dry.code, 73);
  EXPECT_EQ(dry.code, run.code);
  EXPECT_EQ(dry.err, run.err);
  EXPECT_EQ(dry.out, "");
  const auto over = runCli(deformArgs(out.str(), {"--frames", "1-3", "--overwrite", "--dry-run"}));
  ASSERT_EQ(over.code, 0) << over.err;
  EXPECT_EQ(linesOf(over.out)[1].rfind("replace " + (out / "cube.0002.obj"), 0), 0u) << over.out;
  EXPECT_EQ(test::readText(out / "cube.0002.obj"), "precious\n");
  // Bad options: the same usage error.
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--frames", "1-3,", "--dry-run"},
        std::vector<std::string>{"--frames", "1-3,5", "--format", "pc2", "--dry-run"},
        std::vector<std::string>{"--chunk", "3/2", "--dry-run"}}) {
    const auto d = runCli(deformArgs(out.str(), bad));
    std::vector<std::string> real(bad.begin(), bad.end() - 1);
    const auto w = runCli(deformArgs(out.str(), real));
    EXPECT_EQ(d.code, 2) << d.err;
    EXPECT_EQ(d.code, w.code);
    EXPECT_EQ(d.err, w.err);
  }
}

TEST(DryRunCli, JsonEventPerPlannedFile) {
  test::ScratchDir out("cli-dry-json");
  std::vector<std::string> args = {"--log-json"};
  const auto more = deformArgs(out.str(), {"--frames", "1-4", "--format", "pc2", "--dry-run"});
  args.insert(args.end(), more.begin(), more.end());
  const auto r = runCli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  std::vector<std::string> events;  // a warning or two (what pc2 does not carry) aside
  for (const std::string& line : linesOf(r.err))
    if (nlohmann::json::parse(line)["event"] != "warning") events.push_back(line);
  ASSERT_EQ(events.size(), 2u) << r.err;
  const auto planned = nlohmann::json::parse(events[0]);
  EXPECT_EQ(planned["event"], "planned");
  EXPECT_EQ(planned["action"], "new");
  EXPECT_EQ(planned["file"], out / "cube.pc2");
  EXPECT_EQ(planned["frames"], nlohmann::json::parse("[1,2,3,4]"));
  ASSERT_EQ(planned["fill"].size(), 4u);
  EXPECT_EQ(planned["fill"][3]["frame"], 4);
  EXPECT_EQ(planned["fill"][3]["action"], "new");
  const auto done = nlohmann::json::parse(events[1]);
  EXPECT_EQ(done["event"], "dry_run");
  EXPECT_EQ(done["files"], 1);
  EXPECT_EQ(done["write"], 1);
  EXPECT_EQ(done["skip"], 0);
  EXPECT_TRUE(test::listDir(out.path()).empty());
}

TEST(DryRunCli, FrameListsInDeform) {
  test::ScratchDir out("cli-list");
  auto r = runCli(deformArgs(out.str(), {"--frames", "1-10x4,12,20-21"}));
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> objs;
  for (const std::string& name : test::listDir(out.path()))
    if (name.ends_with(".obj")) objs.push_back(name);
  EXPECT_EQ(objs, (std::vector<std::string>{"cube.0001.obj", "cube.0005.obj", "cube.0009.obj",
                                            "cube.0012.obj", "cube.0020.obj", "cube.0021.obj"}));
  // A sequence format needs one range: a usage error naming the format, nothing written.
  test::ScratchDir seq("cli-list-seq");
  r = runCli(deformArgs(seq.str(), {"--frames", "1-10x4,12", "--format", "mdd"}));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("mdd"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--frames 1-10x4,12"), std::string::npos) << r.err;
  EXPECT_TRUE(test::listDir(seq.path()).empty());
  // Evenly spaced as a list is a range.
  r = runCli(deformArgs(seq.str(), {"--frames", "2,4,6", "--format", "mdd"}));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(seq / "cube.mdd"));
}

}  // namespace
}  // namespace fcd
