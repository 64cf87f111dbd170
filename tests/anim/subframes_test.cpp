// Subframes (issue 14): frames start + i * step with any positive step, typed on the command
// line or in a description, on a grid of thousandths so that names can carry them.
#include <gtest/gtest.h>

#include <string>

#include "anim/animation.h"
#include "anim/frame_spec.h"
#include "core/error.h"
#include "core/frame_number.h"

namespace fcd {
namespace {

// Frame i of a range as the issue defines it: start + i * step, computed, never accumulated.
double expected(double start, double step, long long i) {
  return start + static_cast<double>(i) * step;
}

TEST(Subframes, QuarterStepsOverALongRangeNeverDrift) {
  const std::vector<double> f = framesOf(parseFrameSpec("1-100000x0.25"));
  ASSERT_EQ(f.size(), 399997u);  // (100000 - 1) * 4 + 1
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_EQ(f[i], expected(1, 0.25, i)) << i;
  EXPECT_EQ(f.back(), 100000.0);
}

TEST(Subframes, TenthStepsAreComputedNotSummed) {
  // 0.1 is not a binary fraction: a running sum drifts from i * 0.1 within a few steps.
  const std::vector<double> f = framesOf(parseFrameSpec("0-1000x0.1"));
  ASSERT_EQ(f.size(), 10001u) << "the end is reached although 10000 * 0.1 may not be exactly 1000";
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_EQ(f[i], expected(0, 0.1, i)) << i;
}

TEST(Subframes, RangesAndSingleFramesMayBeNonInteger) {
  EXPECT_EQ(parseFrameSpec("1.5"), (FrameRange{1.5, 1.5, 1}));
  EXPECT_EQ(parseFrameSpec("1-12x0.25"), (FrameRange{1, 12, 0.25}));
  EXPECT_EQ(parseFrameSpec("1-12x0.25").count(), 45u);
  EXPECT_EQ(framesOf(parseFrameSpec("-2.5--1x0.5")), (std::vector<double>{-2.5, -2, -1.5, -1}));
  // The end is not passed: 1 + 3 * 0.4 = 2.2 > 2.
  EXPECT_EQ(framesOf(parseFrameSpec("1-2x0.4")), (std::vector<double>{1, 1.4, 1.8}));
  EXPECT_EQ(rangeText(parseFrameSpec("1-12x0.25")), "1-12x0.25");
  EXPECT_EQ(rangeText(parseFrameSpec("1.5")), "1.5");
}

TEST(Subframes, ListsKeepSubframesOnceAndSpotTheirRange) {
  EXPECT_EQ(parseFrameList("1.5,1-2x0.5"), (std::vector<double>{1.5, 1, 2}));
  EXPECT_EQ(FrameSelection::parse("1.5,1,1.25,1.75").asRange(), (FrameRange{1, 1.75, 0.25}));
  EXPECT_FALSE(FrameSelection::parse("1,1.25,2").asRange());
  // Integer lists keep their integer step.
  EXPECT_EQ(FrameSelection::parse("1,3,5").asRange(), (FrameRange{1, 5, 2}));
}

void expectRefused(const std::string& spec, ErrorKind kind, const std::string& words) {
  try {
    parseFrameSpec(spec);
    ADD_FAILURE() << "accepted --frames " << spec;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), kind) << spec;
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << spec << ": " << e.what();
  }
}

TEST(Subframes, FramesOffTheThousandthsAreRefused) {
  expectRefused("1.0004", ErrorKind::Usage, "multiple of 0.001");
  expectRefused("1-2x0.0005", ErrorKind::Usage, "multiple of 0.001");
  expectRefused("1-2x0", ErrorKind::Usage, "positive");
  expectRefused("1-2x-0.5", ErrorKind::Usage, "positive");
  expectRefused("1.", ErrorKind::Usage, "expected N, A-B or A-BxK");
  expectRefused("1e3", ErrorKind::Usage, "unexpected 'e3'");
  expectRefused("inf", ErrorKind::Usage, "no frame number");
  // Within 1e-9 of the grid is on it.
  EXPECT_NO_THROW(parseFrameSpec("1.0000000001"));
}

std::string description(const std::string& frames) {
  return R"j({"version": 1, "frames": )j" + frames +
         R"j(, "channels": [{"target": "Sx(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1, 2]}}]}]})j";
}

TEST(Subframes, DescriptionsTakeNonIntegerFrames) {
  const Animation a =
      parseAnimation(description(R"({"start": 1.5, "end": 3, "step": 0.25, "fps": 24})"), "t");
  EXPECT_EQ(a.frames, (FrameRange{1.5, 3, 0.25}));
  EXPECT_EQ(a.frames.count(), 7u);
  EXPECT_EQ(parseAnimation(description(R"({"start": 1, "end": 9, "step": 2})"), "t").frames,
            (FrameRange{1, 9, 2}));
}

TEST(Subframes, Version2DescriptionsTakeThemToo) {
  std::string text = description(R"({"start": 1, "end": 2, "step": 0.25})");
  text.replace(text.find(R"("version": 1)"), 12, R"("version": 2)");
  const Animation a = parseAnimation(text, "t");
  EXPECT_EQ(a.version, 2);
  EXPECT_EQ(a.frames, (FrameRange{1, 2, 0.25}));
}

void expectDescriptionRefused(const std::string& frames, const std::string& words) {
  try {
    parseAnimation(description(frames), "t.json");
    ADD_FAILURE() << "accepted " << frames;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid) << frames;
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << frames << ": " << e.what();
  }
}

TEST(Subframes, DescriptionFramesOffTheThousandthsAreRefused) {
  expectDescriptionRefused(R"({"start": 1, "end": 2, "step": 0.0004})", "multiple of 0.001");
  expectDescriptionRefused(R"({"start": 1.0005, "end": 2})", "multiple of 0.001");
  expectDescriptionRefused(R"({"start": 1, "end": 2, "step": 0})", "/frames/step");
  expectDescriptionRefused(R"({"start": 1, "end": 2, "step": -0.5})", "/frames/step");
}

TEST(Subframes, FrameNamesAndTexts) {
  EXPECT_EQ(frameName(1.25, 4, true), "0001.250");
  EXPECT_EQ(frameName(2, 4, true), "0002.000");
  EXPECT_EQ(frameName(12345.5, 4, true), "12345.500");
  EXPECT_EQ(frameName(-1.5, 4, true), "-0001.500");
  EXPECT_EQ(frameName(7, 4, false), "0007");
  EXPECT_EQ(frameName(0.1 + 0.2, 0, true), "0.300") << "0.30000000000000004 is on the grid";
  EXPECT_EQ(frameText(1.25), "1.25");
  EXPECT_EQ(frameText(-3), "-3");
  EXPECT_EQ(frameText(2.5), "2.5");
  EXPECT_FALSE(anySubframe({1, 2, 3}));
  EXPECT_TRUE(anySubframe({1, 2.5, 3}));
}

}  // namespace
}  // namespace fcd
