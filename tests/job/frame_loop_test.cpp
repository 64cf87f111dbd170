// The frame loop (job/frame_loop.cpp) as a run meets it: workers compute frames side by side
// and each publishes its own in turn, so the output and the frames heard of are in frame order
// whatever the number of workers, and a run stopped midway keeps a start of whole frames.
#include "job/frame_loop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "core/checksum.h"
#include "core/error.h"
#include "record/journal.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::ScratchDir;
using test::testdata;

DeformOptions spotJob(const std::string& out, const std::string& format, int frames, int threads) {
  DeformOptions o;
  o.animation_path = testdata("anim/taper_twist.json");
  o.mesh_path = testdata("meshes/spot.obj");
  o.out_dir = out;
  o.format = format;
  o.frames = FrameRange{1, static_cast<double>(frames), 1};
  o.threads = threads;
  return o;
}

std::vector<double> oneTo(int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i) v.push_back(i);
  return v;
}

std::vector<std::string> objFrames(int n) {
  std::vector<std::string> names;
  for (int i = 1; i <= n; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "spot.%04d.obj", i);
    names.emplace_back(name);
  }
  return names;
}

// Five workers hand the frames on in order: the file is the one thread's bytes, and the
// whole-file checksum summed as the frames were written is that of the file's bytes.
TEST(FrameLoop, ManyWorkersPublishInFrameOrder) {
  for (const char* format : {"pc2", "mdd"}) {
    ScratchDir one("fl-one"), five("fl-five");
    Diagnostics diag;
    runDeform(spotJob(one.str(), format, 24, 1), builtinFormats(), diag);
    std::vector<double> heard;
    runDeform(spotJob(five.str(), format, 24, 5), builtinFormats(), diag,
              [&](const FrameWritten& f) { heard.push_back(f.frame); });
    EXPECT_EQ(heard, oneTo(24)) << format;
    const std::string name = std::string("spot.") + format;
    const std::string bytes = test::readText(five / name);
    EXPECT_EQ(bytes, test::readText(one / name)) << format;
    const Manifest m = readJobRecord(five / (name + ".manifest.json"));
    ASSERT_TRUE(m.complete) << format;
    EXPECT_EQ(m.complete->checksum, checksumHex(bytes)) << format;
  }
}

// A failure while a frame is published (here the caller's, on hearing of frame 6) stops the
// workers: the run ends with that error, nothing after frame 6 is published, and the frames
// that were under way leave no temporaries.
TEST(FrameLoop, AFailureWhilePublishingStopsTheOtherWorkers) {
  ScratchDir out("fl-throw");
  Diagnostics diag;
  std::vector<double> heard;
  EXPECT_THROW(runDeform(spotJob(out.str(), "obj", 40, 4), builtinFormats(), diag,
                         [&](const FrameWritten& f) {
                           heard.push_back(f.frame);
                           if (f.frame == 6) throw std::runtime_error("stop here");
                         }),
               std::runtime_error);
  EXPECT_EQ(heard, oneTo(6));
  std::vector<std::string> want = objFrames(6);
  want.push_back("spot.obj.manifest.json");
  EXPECT_EQ(test::listDir(out.path()), want);
}

// Cancelled with three workers: the frames under way are finished and published, in order, so
// the folder holds frames 1 to k (3 <= k <= 6) and no later one.
TEST(FrameLoop, CancelWithSeveralWorkersKeepsAStartOfWholeFrames) {
  ScratchDir out("fl-cancel");
  Diagnostics diag;
  std::atomic<int> stop{0};
  DeformOptions o = spotJob(out.str(), "obj", 50, 3);
  o.cancel = &stop;
  std::vector<double> heard;
  try {
    runDeform(o, builtinFormats(), diag, [&](const FrameWritten& f) {
      heard.push_back(f.frame);
      if (heard.size() == 3) stop = 15;
    });
    FAIL() << "expected an interruption";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Interrupted);
  }
  const int k = static_cast<int>(heard.size());
  EXPECT_GE(k, 3);
  EXPECT_LE(k, 6);
  EXPECT_EQ(heard, oneTo(k));
  std::vector<std::string> want = objFrames(k);
  want.push_back("spot.obj.manifest.json");
  EXPECT_EQ(test::listDir(out.path()), want);
}

}  // namespace
}  // namespace fcd
