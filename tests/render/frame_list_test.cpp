#include "render/frame_list.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace fcd {
namespace {

TEST(FrameList, ParsesItemsAndRanges) {
  EXPECT_EQ(parseFrameList("1,12,24", 16), (std::vector<double>{1, 12, 24}));
  EXPECT_EQ(parseFrameList("1-48x12", 16), (std::vector<double>{1, 13, 25, 37}));
  EXPECT_EQ(parseFrameList("5,1-3,5", 16), (std::vector<double>{5, 1, 2, 3}));
  EXPECT_EQ(parseFrameList("-2", 16), (std::vector<double>{-2}));
}

TEST(FrameList, RejectsBadLists) {
  for (const std::string bad : {"", "1,", ",1", "1,,2", "a", "3-1", "1-100"}) {
    try {
      parseFrameList(bad, 16);
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Usage) << bad;
      EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
    }
  }
}

TEST(FrameList, SpreadsFramesOverTheRange) {
  EXPECT_EQ(spreadFrames({1, 48, 1}, 4), (std::vector<double>{1, 17, 32, 48}));
  EXPECT_EQ(spreadFrames({1, 3, 1}, 4), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(spreadFrames({0, 100, 10}, 3), (std::vector<double>{0, 50, 100}));
  EXPECT_EQ(spreadFrames({7, 7, 1}, 4), (std::vector<double>{7}));
  EXPECT_EQ(spreadFrames({1, 10, 1}, 1), (std::vector<double>{1}));
}

}  // namespace
}  // namespace fcd
