// Output names from patterns: fields expanded here (never by printf), names kept inside the folder.
#include "job/output_names.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace fcd {
namespace {

TEST(OutputNames, Fields) {
  EXPECT_EQ(expandNamePattern(defaultNamePattern(false), "bunny", 1, "obj"), "bunny.0001.obj");
  EXPECT_EQ(expandNamePattern(defaultNamePattern(false), "bunny", 12345, "obj"), "bunny.12345.obj");
  EXPECT_EQ(expandNamePattern(defaultNamePattern(true), "bunny", 7, "pc2"), "bunny.pc2");
  EXPECT_EQ(expandNamePattern("{stem}_{frame}.{ext}", "a", 7, "obj"), "a_7.obj");
  EXPECT_EQ(expandNamePattern("f{frame:06}", "a", 42, "obj"), "f000042");
  EXPECT_EQ(expandNamePattern("{frame:03}", "a", -4, "obj"), "-004");
  EXPECT_EQ(expandNamePattern("%s%n%d{frame}", "a", 3, "obj"), "%s%n%d3") << "no printf";
}

TEST(OutputNames, BadPatternsAreUsageErrors) {
  for (const char* bad : {"{bogus}.obj", "{frame", "frame}", "../{frame}.obj", "a/{frame}.obj",
                          "{frame:4}", "{frame:00}", "..", ".", ""}) {
    try {
      checkNamePattern(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Usage) << bad;
    }
  }
  EXPECT_NO_THROW(checkNamePattern("shot.{frame:04}.{stem}.obj"));
}

}  // namespace
}  // namespace fcd
