// Frame ranges as typed on the command line.
#include "anim/frame_spec.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace fcd {
namespace {

TEST(FrameSpec, Forms) {
  EXPECT_EQ(parseFrameSpec("12"), (FrameRange{12, 12, 1}));
  EXPECT_EQ(parseFrameSpec("1-48"), (FrameRange{1, 48, 1}));
  EXPECT_EQ(parseFrameSpec("1-48x2"), (FrameRange{1, 48, 2}));
  EXPECT_EQ(parseFrameSpec("-5--2"), (FrameRange{-5, -2, 1}));
  EXPECT_EQ(framesOf({1, 48, 23}), (std::vector<double>{1, 24, 47}));
  EXPECT_EQ(framesOf({-2, 1, 1}), (std::vector<double>{-2, -1, 0, 1}));
  EXPECT_EQ(framesOf({5, 5, 3}), (std::vector<double>{5}));
}

TEST(FrameSpec, ErrorsAreUsageNamingTheOption) {
  for (const char* bad : {"", "a", "1-", "1-b", "5-1", "1-4x0", "1-4x", "1-4y2", "1.5.2", "1..5"}) {
    try {
      parseFrameSpec(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Usage) << bad;
      EXPECT_EQ(e.where(), std::string("--frames ") + bad);
    }
  }
  // Well-formed but absurd ranges are a limit (65), not a typo (docs/robustness.md).
  for (const char* absurd : {"99999999999", "1-2000000000"}) {
    try {
      parseFrameSpec(absurd);
      ADD_FAILURE() << "accepted '" << absurd << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::DataInvalid) << absurd;
      EXPECT_EQ(e.where(), std::string("--frames ") + absurd);
    }
  }
}

}  // namespace
}  // namespace fcd
