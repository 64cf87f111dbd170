// Inputs the fuzzers found, kept in testdata/bad/ and replayed here through the library so
// that each stays fixed. One test per finding, named after what went wrong.
#include <gtest/gtest.h>

#include "anim/animation.h"
#include "core/error.h"
#include "support/golden.h"

namespace fcd {
namespace {

// fuzz_description, first run: nlohmann throws out_of_range (not parse_error) for a number
// beyond double, which escaped parseAnimation and ended as "internal" with exit 74.
TEST(FuzzRegression, NumberOverflowIsADataErrorWithItsPlace) {
  const std::string path = test::testdata("bad/anim/number_overflow.json");
  try {
    loadAnimation(path);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(e.where(), path + ":3:94");
    EXPECT_STREQ(e.what(), (path + ":3:94: invalid JSON: number overflow parsing '1e400'").c_str());
  }
}

}  // namespace
}  // namespace fcd
