#include "fsys/temp_name.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>

namespace fcd {
namespace {

TEST(TempName, NamesTheTargetTheNodeThePidAndRandomBits) {
  const std::string name = temporaryName("spot.0001.obj");
  EXPECT_EQ(
      name.rfind(".spot.0001.obj.tmp-" + nodeId() + "-" + std::to_string(::getpid()) + "-", 0), 0u)
      << name;
  const auto owner = parseTemporaryName(name);
  ASSERT_TRUE(owner);
  EXPECT_EQ(owner->target, "spot.0001.obj");
  EXPECT_EQ(owner->node, nodeId());
  EXPECT_EQ(owner->pid, ::getpid());
  EXPECT_EQ(nodeId().size(), 16u);
  // Two temporaries of one name in one process differ (random bits), so two containers whose
  // runs are both PID 1 cannot collide either.
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) seen.insert(temporaryName("a.obj"));
  EXPECT_EQ(seen.size(), 100u);
}

TEST(TempName, ParsesFcdeform1NamesAndRefusesOthers) {
  const auto legacy = parseTemporaryName(".spot.manifest.json.tmp-4242");
  ASSERT_TRUE(legacy);
  EXPECT_EQ(legacy->target, "spot.manifest.json");
  EXPECT_EQ(legacy->node, "");
  EXPECT_EQ(legacy->pid, 4242);
  for (const char* other : {"spot.0001.obj", ".spot.pc2.partial", ".tmp-1", "x.tmp-1",
                            ".a.tmp-0123456789abcdeg-1-deadbeef", ".a.tmp-0123-1-deadbeef",
                            ".a.tmp-0123456789abcdef-1-deadbee"})
    EXPECT_FALSE(parseTemporaryName(other)) << other;
}

TEST(TempName, StaleOnThisNodeWhenTheProcessIsGoneElsewhereOnlyWhenOld) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a PID that is surely gone
  const std::time_t now = std::time(nullptr);
  EXPECT_TRUE(isStaleTemporary({"a", nodeId(), child}, now, now));
  EXPECT_FALSE(isStaleTemporary({"a", nodeId(), ::getpid()}, now - 10 * kForeignTemporaryAge, now))
      << "a live run's temporary is never stale, however old";
  // Another host or container: PID 1 there says nothing about this machine's PID 1.
  EXPECT_FALSE(isStaleTemporary({"a", "0123456789abcdef", 1}, now - 60, now));
  EXPECT_TRUE(isStaleTemporary({"a", "0123456789abcdef", 1}, now - kForeignTemporaryAge - 1, now));
  EXPECT_TRUE(isStaleTemporary({"a", "", 1}, now - kForeignTemporaryAge - 1, now));
}

}  // namespace
}  // namespace fcd
