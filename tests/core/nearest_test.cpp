// Nearest-name hints: case-insensitive edit distance, and no hint for a name far from all.
#include "core/nearest.h"

#include <gtest/gtest.h>

namespace fcd {
namespace {

TEST(Nearest, EditDistanceIgnoresCase) {
  EXPECT_EQ(editDistance("Rz(W)", "Rz(w)"), 0u);
  EXPECT_EQ(editDistance("defrom", "deform"), 2u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(Nearest, NamesAPlausibleSlip) {
  const std::vector<std::string> commands{"deform", "compare", "validate", "info"};
  EXPECT_EQ(nearestName("defrom", commands), "deform");
  EXPECT_EQ(nearestName("COMPARE", commands), "compare");
  EXPECT_EQ(nearestName("valid", commands), "validate");  // a prefix
  EXPECT_EQ(nearestName("render", commands), std::nullopt);
  EXPECT_EQ(nearestName("deg", {"degrees", "radians"}), "degrees");
  EXPECT_EQ(nearestName("smooth", {"linear", "step"}), std::nullopt);
}

}  // namespace
}  // namespace fcd
