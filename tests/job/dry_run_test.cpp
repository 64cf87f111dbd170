// planDeform (`deform --dry-run`): it says what a run would do with each file, deciding as
// the run does, and writes nothing; and frame lists in deform.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "anim/frame_spec.h"
#include "core/error.h"
#include "job/deform_job.h"
#include "support/golden.h"

namespace fcd {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;
using test::testdata;

DeformOptions cubeJob(const std::string& out, const std::string& frames = "1-6") {
  DeformOptions o;
  o.animation_path = testdata("anim/twist.json");
  o.mesh_path = testdata("meshes/cube.obj");
  o.out_dir = out;
  o.frames = FrameSelection::parse(frames);
  return o;
}

// Every entry of |dir| with its inode, size and mtime, and the folder's own mtime and size:
// equal before and after a call that must not write.
std::string snapshot(const fs::path& dir) {
  std::string s;
  auto add = [&](const std::string& name, const struct stat& st) {
    s += name + " " + std::to_string(st.st_ino) + " " + std::to_string(st.st_size) + " " +
         std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec) + "\n";
  };
  struct stat st {};
  ::lstat(dir.c_str(), &st);
  add(".", st);
  std::map<std::string, struct stat> entries;
  for (const auto& e : fs::directory_iterator(dir)) {
    ::lstat(e.path().c_str(), &st);
    entries[e.path().filename().string()] = st;
  }
  for (const auto& [name, est] : entries) add(name, est);
  return s;
}

// "action frame" per planned file, e.g. "new 1".
std::vector<std::string> actions(const DryRunResult& r) {
  std::vector<std::string> out;
  for (const PlannedOutput& p : r.outputs)
    out.push_back(std::string(actionName(p.action)) + " " +
                  (p.frames.size() == 1 ? frameText(p.frames[0]) : "seq"));
  return out;
}

std::vector<std::string> fill(const PlannedOutput& p) {
  std::vector<std::string> out;
  for (const PlannedFrame& f : p.fill)
    out.push_back(std::string(actionName(f.action)) + " " + frameText(f.frame));
  return out;
}

void flipByte(const std::string& path, std::streamoff at) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(at);
  char c = 0;
  f.get(c);
  f.seekp(at);
  f.put(static_cast<char>(c ^ 1));
}

std::string errorOf(const std::function<void()>& call, ErrorKind* kind = nullptr) {
  try {
    call();
  } catch (const Error& e) {
    if (kind) *kind = e.kind();
    return e.what();
  }
  return "";
}

TEST(DryRun, EmptyFolderIsAllNewAndStaysEmpty) {
  ScratchDir out("dry-empty");
  Diagnostics diag;
  const std::string before = snapshot(out.path());
  const DryRunResult r = planDeform(cubeJob(out.str(), "1-3"), builtinFormats(), diag);
  EXPECT_EQ(actions(r), (std::vector<std::string>{"new 1", "new 2", "new 3"}));
  EXPECT_EQ(r.outputs[0].file, out / "cube.0001.obj");
  EXPECT_EQ(snapshot(out.path()), before);
  EXPECT_TRUE(test::listDir(out.path()).empty());
}

TEST(DryRun, ResumeSaysSkipMissingAndDamagedAsTheRunThenDoes) {
  ScratchDir out("dry-resume");
  Diagnostics diag;
  runDeform(cubeJob(out.str(), "1-4"), builtinFormats(), diag);
  fs::remove(out / "cube.0002.obj");
  flipByte(out / "cube.0003.obj", 10);
  DeformOptions o = cubeJob(out.str(), "1-6");
  o.resume = true;
  const std::string before = snapshot(out.path());
  const DryRunResult r = planDeform(o, builtinFormats(), diag);
  EXPECT_EQ(actions(r), (std::vector<std::string>{"skip 1", "missing 2", "damaged 3", "skip 4",
                                                  "new 5", "new 6"}));
  EXPECT_EQ(snapshot(out.path()), before) << "the dry run wrote something";
  // The run does what the dry run said: it writes exactly the frames not marked skip.
  std::vector<double> written;
  runDeform(o, builtinFormats(), diag, [&](const FrameWritten& f) {
    if (!f.skipped) written.push_back(f.frame);
  });
  EXPECT_EQ(written, (std::vector<double>{2, 3, 5, 6}));
  EXPECT_EQ(actions(planDeform(o, builtinFormats(), diag)),
            (std::vector<std::string>{"skip 1", "skip 2", "skip 3", "skip 4", "skip 5", "skip 6"}));
}

TEST(DryRun, CollisionIsTheRunsErrorAndOverwriteSaysReplace) {
  ScratchDir out("dry-collide");
  Diagnostics diag;
  std::ofstream(out / "cube.0002.obj") << "precious\n";
  const std::string before = snapshot(out.path());
  ErrorKind dry_kind{}, run_kind{};
  const std::string dry =
      errorOf([&] { planDeform(cubeJob(out.str(), "1-3"), builtinFormats(), diag); }, &dry_kind);
  EXPECT_EQ(snapshot(out.path()), before);
  const std::string run =
      errorOf([&] { runDeform(cubeJob(out.str(), "1-3"), builtinFormats(), diag); }, &run_kind);
  ASSERT_FALSE(run.empty());
  EXPECT_EQ(dry, run);
  EXPECT_EQ(dry_kind, run_kind);
  EXPECT_EQ(dry_kind, ErrorKind::CannotCreate);
  DeformOptions o = cubeJob(out.str(), "1-3");
  o.overwrite = true;
  EXPECT_EQ(actions(planDeform(o, builtinFormats(), diag)),
            (std::vector<std::string>{"new 1", "replace 2", "new 3"}));
  EXPECT_EQ(test::readText(out / "cube.0002.obj"), "precious\n");
}

TEST(DryRun, AnotherJobsFolderIsTheRunsError) {
  ScratchDir out("dry-other");
  Diagnostics diag;
  runDeform(cubeJob(out.str(), "1-2"), builtinFormats(), diag);
  DeformOptions other = cubeJob(out.str(), "1-2");
  other.animation_path = testdata("anim/taper.json");
  other.resume = true;
  const std::string before = snapshot(out.path());
  ErrorKind dry_kind{}, run_kind{};
  const std::string dry = errorOf([&] { planDeform(other, builtinFormats(), diag); }, &dry_kind);
  EXPECT_EQ(snapshot(out.path()), before);
  const std::string run = errorOf([&] { runDeform(other, builtinFormats(), diag); }, &run_kind);
  ASSERT_FALSE(run.empty());
  EXPECT_EQ(dry, run);
  EXPECT_EQ(dry_kind, run_kind);
}

TEST(DryRun, PointCacheListsOneFileAndTheFramesItWouldFill) {
  ScratchDir out("dry-pc2");
  Diagnostics diag;
  DeformOptions first = cubeJob(out.str(), "1-6");
  first.format = "pc2";
  first.chunk = Chunk{1, 2};
  runDeform(first, builtinFormats(), diag);  // frames 1-3 in .cube.pc2.partial
  DeformOptions all = cubeJob(out.str(), "1-6");
  all.format = "pc2";
  all.resume = true;
  const std::string before = snapshot(out.path());
  DryRunResult r = planDeform(all, builtinFormats(), diag);
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_EQ(r.outputs[0].file, out / "cube.pc2");
  EXPECT_EQ(r.outputs[0].action, OutputAction::New);
  EXPECT_EQ(fill(r.outputs[0]),
            (std::vector<std::string>{"skip 1", "skip 2", "skip 3", "new 4", "new 5", "new 6"}));
  // Without --resume the claimed frames are in the way, as for the run.
  all.resume = false;
  DeformOptions second = all;
  second.chunk = Chunk{2, 2};
  EXPECT_EQ(fill(planDeform(second, builtinFormats(), diag).outputs[0]),
            (std::vector<std::string>{"new 4", "new 5", "new 6"}));
  const std::string dry = errorOf([&] { planDeform(all, builtinFormats(), diag); });
  EXPECT_EQ(snapshot(out.path()), before);
  EXPECT_FALSE(dry.empty());
  EXPECT_EQ(dry, errorOf([&] { runDeform(all, builtinFormats(), diag); }));
  // A frame of the file damaged: that one is rewritten.
  all.resume = true;
  runDeform(all, builtinFormats(), diag);
  ASSERT_TRUE(fs::exists(out / "cube.pc2"));
  EXPECT_EQ(planDeform(all, builtinFormats(), diag).outputs[0].action, OutputAction::Skip);
  flipByte(out / "cube.pc2", 32 + 8 * 12 * 4 + 5);  // in frame 5 (cube: 8 points)
  r = planDeform(all, builtinFormats(), diag);
  EXPECT_EQ(r.outputs[0].action, OutputAction::Damaged);
  EXPECT_EQ(fill(r.outputs[0]), (std::vector<std::string>{"skip 1", "skip 2", "skip 3", "skip 4",
                                                          "damaged 5", "skip 6"}));
  fs::remove(out / "cube.pc2");
  r = planDeform(all, builtinFormats(), diag);
  EXPECT_EQ(r.outputs[0].action, OutputAction::Missing);
  EXPECT_EQ(fill(r.outputs[0])[0], "missing 1");
}

TEST(DryRun, GlbIsOneFile) {
  ScratchDir out("dry-glb");
  Diagnostics diag;
  DeformOptions o = cubeJob(out.str(), "1-4");
  o.format = "glb";
  DryRunResult r = planDeform(o, builtinFormats(), diag);
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_EQ(r.outputs[0].action, OutputAction::New);
  EXPECT_EQ(r.outputs[0].frames, (std::vector<double>{1, 2, 3, 4}));
  runDeform(o, builtinFormats(), diag);
  o.resume = true;
  EXPECT_EQ(planDeform(o, builtinFormats(), diag).outputs[0].action, OutputAction::Skip);
  flipByte(out / "cube.glb", 100);
  EXPECT_EQ(planDeform(o, builtinFormats(), diag).outputs[0].action, OutputAction::Damaged);
}

TEST(DryRun, NoManifestResumeReplaces) {
  ScratchDir out("dry-nomanifest");
  Diagnostics diag;
  DeformOptions o = cubeJob(out.str(), "1-2");
  o.manifest = false;
  runDeform(o, builtinFormats(), diag);
  o.resume = true;
  EXPECT_EQ(actions(planDeform(o, builtinFormats(), diag)),
            (std::vector<std::string>{"replace 1", "replace 2"}));
}

TEST(FrameListDeform, WritesExactlyTheListedFrames) {
  ScratchDir out("list");
  Diagnostics diag;
  DeformOptions o = cubeJob(out.str(), "1-10x2,15,20-22,3");
  runDeform(o, builtinFormats(), diag);
  std::vector<std::string> frames;
  for (const std::string& name : test::listDir(out.path()))
    if (name.ends_with(".obj")) frames.push_back(name);
  EXPECT_EQ(frames, (std::vector<std::string>{"cube.0001.obj", "cube.0003.obj", "cube.0005.obj",
                                              "cube.0007.obj", "cube.0009.obj", "cube.0015.obj",
                                              "cube.0020.obj", "cube.0021.obj", "cube.0022.obj"}));
}

TEST(FrameListDeform, ChunksSplitTheList) {
  ScratchDir whole("list-whole"), parts("list-parts");
  Diagnostics diag;
  runDeform(cubeJob(whole.str(), "2,4,9-11,30"), builtinFormats(), diag);
  std::vector<double> seen;
  for (int i : {1, 2, 3}) {
    DeformOptions c = cubeJob(parts.str(), "2,4,9-11,30");
    c.chunk = Chunk{i, 3};
    const DryRunResult plan = planDeform(c, builtinFormats(), diag);
    EXPECT_EQ(plan.outputs.size(), 2u);
    for (const PlannedOutput& p : plan.outputs) seen.push_back(p.frames[0]);
    runDeform(c, builtinFormats(), diag);
  }
  EXPECT_EQ(seen, (std::vector<double>{2, 4, 9, 10, 11, 30}));
  ASSERT_EQ(test::listDir(whole.path()), test::listDir(parts.path()));
  for (const std::string& name : test::listDir(whole.path()))
    EXPECT_EQ(test::readText(whole / name), test::readText(parts / name)) << name;
}

TEST(FrameListDeform, SequenceFormatsTakeOnlyOneRange) {
  ScratchDir out("list-seq");
  Diagnostics diag;
  for (const char* format : {"pc2", "mdd", "glb"}) {
    DeformOptions o = cubeJob(out.str(), "1-5,7");
    o.format = format;
    ErrorKind kind{};
    const std::string what = errorOf([&] { planDeform(o, builtinFormats(), diag); }, &kind);
    EXPECT_EQ(kind, ErrorKind::Usage) << format;
    EXPECT_NE(what.find("--frames 1-5,7"), std::string::npos) << what;
    EXPECT_NE(what.find(format), std::string::npos) << what;
    EXPECT_EQ(errorOf([&] { runDeform(o, builtinFormats(), diag); }), what);
    // A list that is one range is that range.
    o.frames = FrameSelection::parse("1,3,5,7");
    const DryRunResult r = planDeform(o, builtinFormats(), diag);
    EXPECT_EQ(r.outputs.at(0).frames, (std::vector<double>{1, 3, 5, 7})) << format;
  }
  EXPECT_TRUE(test::listDir(out.path()).empty());
}

TEST(FrameListDeform, OneParserForDeformPlotAndPreview) {
  // deform's FrameSelection is parseFrameList, which plot and preview call.
  for (const char* text : {"1-10x2,15,20-22", "5,1-3,5", "-2", "7"})
    EXPECT_EQ(FrameSelection::parse(text).frames, parseFrameList(text)) << text;
  EXPECT_EQ(FrameSelection::parse("1-10x2,15,20-22").frames,
            (std::vector<double>{1, 3, 5, 7, 9, 15, 20, 21, 22}));
  EXPECT_EQ(FrameSelection::parse("1,3,5").asRange(), (FrameRange{1, 5, 2}));
  EXPECT_EQ(FrameSelection::parse("5,1,3").asRange(), (FrameRange{1, 5, 2}));
  EXPECT_FALSE(FrameSelection::parse("1,2,4").asRange());
  EXPECT_EQ(FrameSelection(FrameRange{1, 11, 3}).frames, (std::vector<double>{1, 4, 7, 10}));
  for (const char* bad : {"1,,2", "1-", "a,1", ","}) {
    ErrorKind kind{};
    errorOf([&] { FrameSelection::parse(bad); }, &kind);
    EXPECT_EQ(kind, ErrorKind::Usage) << bad;
  }
  ErrorKind kind{};
  errorOf([&] { FrameSelection::parse("1-600000,600001-1200000"); }, &kind);
  EXPECT_EQ(kind, ErrorKind::DataInvalid) << "over kMaxFramesPerRun is a limit (65)";
}

}  // namespace
}  // namespace fcd
