#include "job/deform_job.h"

#include <gtest/gtest.h>

#include <atomic>
#include <sstream>

#include "anim/frame_spec.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/file_read.h"
#include "fsys/atomic_file.h"
#include "record/journal.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::ScratchDir;
using test::testdata;

DeformOptions spotJob(const std::string& out) {
  DeformOptions o;
  o.animation_path = testdata("anim/taper_twist.json");
  o.mesh_path = testdata("meshes/spot.obj");
  o.out_dir = out;
  return o;
}

TEST(ChunkFrames, PiecesAreContiguousNearlyEqualAndCoverTheRange) {
  const std::vector<double> frames = framesOf({1, 10, 1});
  std::vector<double> joined;
  for (int i = 1; i <= 3; ++i) {
    const auto part = chunkFrames(frames, {i, 3});
    EXPECT_GE(part.size(), 3u);
    EXPECT_LE(part.size(), 4u);
    joined.insert(joined.end(), part.begin(), part.end());
  }
  EXPECT_EQ(joined, frames);
  EXPECT_TRUE(chunkFrames(framesOf({1, 2, 1}), {3, 4}).size() <= 1);
  EXPECT_THROW(chunkFrames(frames, {5, 4}), Error);
  EXPECT_THROW(chunkFrames(frames, {0, 4}), Error);
}

TEST(FrameSpec, ParsesRangesWithSteps) {
  EXPECT_EQ(parseFrameSpec("12"), (FrameRange{12, 12, 1}));
  EXPECT_EQ(parseFrameSpec("1-48"), (FrameRange{1, 48, 1}));
  EXPECT_EQ(parseFrameSpec("1-48x4"), (FrameRange{1, 48, 4}));
  EXPECT_EQ(parseFrameSpec("-5--1"), (FrameRange{-5, -1, 1}));
  EXPECT_EQ(framesOf(parseFrameSpec("1-10x4")), (std::vector<double>{1, 5, 9}));
  for (const char* bad : {"", "a", "5-1", "1-10x0", "1-2-3", "0-1000000000000"})
    EXPECT_THROW(parseFrameSpec(bad), Error) << bad;
}

TEST(DeformJob, ThreadCountDoesNotChangeBytes) {
  ScratchDir one("t1"), two("t2");
  Diagnostics diag;
  DeformOptions a = spotJob(one.str()), b = spotJob(two.str());
  a.frames = b.frames = FrameRange{1, 12, 1};
  a.threads = 1;
  b.threads = 3;
  runDeform(a, builtinFormats(), diag);
  runDeform(b, builtinFormats(), diag);
  ASSERT_EQ(test::listDir(one.path()), test::listDir(two.path()));
  for (const std::string& name : test::listDir(one.path()))
    EXPECT_EQ(test::readText(one / name), test::readText(two / name)) << name;
}

TEST(DeformJob, ChunksWriteTheBytesOfOneRunIncludingTheManifest) {
  ScratchDir whole("whole"), parts("parts");
  Diagnostics diag;
  DeformOptions w = spotJob(whole.str());
  w.frames = FrameRange{1, 10, 1};
  runDeform(w, builtinFormats(), diag);
  for (int i : {3, 1, 2}) {  // any order
    DeformOptions c = spotJob(parts.str());
    c.frames = FrameRange{1, 10, 1};
    c.chunk = Chunk{i, 3};
    runDeform(c, builtinFormats(), diag);
  }
  ASSERT_EQ(test::listDir(whole.path()), test::listDir(parts.path()));
  for (const std::string& name : test::listDir(whole.path()))
    EXPECT_EQ(test::readText(whole / name), test::readText(parts / name)) << name;
}

TEST(DeformJob, ExistingOutputsStopTheRunBeforeAnyWork) {
  ScratchDir out("exists");
  Diagnostics diag;
  DeformOptions o = spotJob(out.str());
  o.frames = FrameRange{1, 3, 1};
  runDeform(o, builtinFormats(), diag);
  std::filesystem::remove(out / "spot.0001.obj");
  try {
    runDeform(o, builtinFormats(), diag);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::CannotCreate);
    EXPECT_NE(std::string(e.what()).find("spot.0002.obj"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out / "spot.0001.obj")) << "work was done before the check";
  // Another chunk's frames in the folder are not in the way.
  DeformOptions other = o;
  other.frames = FrameRange{4, 5, 1};
  EXPECT_NO_THROW(runDeform(other, builtinFormats(), diag));
}

TEST(DeformJob, ResumeRewritesOnlyWhatTheManifestDoesNotVouchFor) {
  ScratchDir out("resume");
  Diagnostics diag;
  DeformOptions o = spotJob(out.str());
  o.frames = FrameRange{1, 4, 1};
  runDeform(o, builtinFormats(), diag);
  const std::string good2 = test::readText(out / "spot.0002.obj");
  // Frame 2 damaged (same size, other bytes), frame 3 removed.
  std::string bad = good2;
  bad[bad.size() / 2] ^= 1;
  writeFileAtomic(out / "spot.0002.obj", bad);
  std::filesystem::remove(out / "spot.0003.obj");
  o.resume = true;
  std::vector<double> written, skipped;
  runDeform(o, builtinFormats(), diag,
            [&](const FrameWritten& f) { (f.skipped ? skipped : written).push_back(f.frame); });
  EXPECT_EQ(written, (std::vector<double>{2, 3}));
  EXPECT_EQ(skipped, (std::vector<double>{1, 4}));
  EXPECT_EQ(test::readText(out / "spot.0002.obj"), good2);
  const Manifest m = readJobRecord(out / "spot.obj.manifest.json");
  ASSERT_EQ(m.frames.size(), 4u);
  for (const ManifestEntry& e : m.frames)
    EXPECT_EQ(e.checksum, checksumHex(test::readText(out / e.file))) << e.file;
}

TEST(DeformJob, CancelStopsBetweenFramesAndLeavesOnlyWholeFiles) {
  ScratchDir out("cancel");
  Diagnostics diag;
  std::atomic<int> stop{0};
  DeformOptions o = spotJob(out.str());
  o.frames = FrameRange{1, 50, 1};
  o.threads = 1;
  o.cancel = &stop;
  int seen = 0;
  try {
    runDeform(o, builtinFormats(), diag, [&](const FrameWritten&) {
      if (++seen == 3) stop = 15;
    });
    FAIL() << "expected an interruption";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Interrupted);
  }
  const auto names = test::listDir(out.path());
  EXPECT_EQ(names, (std::vector<std::string>{"spot.0001.obj", "spot.0002.obj", "spot.0003.obj",
                                             "spot.obj.manifest.json"}));
}

TEST(DeformJob, OneFrameToStdoutIsTheFileBytes) {
  ScratchDir out("stdout");
  Diagnostics diag;
  DeformOptions file = spotJob(out.str());
  file.frames = FrameRange{12, 12, 1};
  runDeform(file, builtinFormats(), diag);
  std::ostringstream sink;
  DeformOptions pipe = spotJob("-");
  pipe.frames = FrameRange{12, 12, 1};
  pipe.stdout_sink = &sink;
  pipe.mesh_path = "-";
  pipe.input_format = "obj";
  pipe.mesh_bytes = test::readText(testdata("meshes/spot.obj"));
  runDeform(pipe, builtinFormats(), diag);
  EXPECT_EQ(sink.str(), test::readText(out / "spot.0012.obj"));
  pipe.frames = FrameRange{1, 2, 1};
  EXPECT_THROW(runDeform(pipe, builtinFormats(), diag), Error);
}

}  // namespace
}  // namespace fcd
