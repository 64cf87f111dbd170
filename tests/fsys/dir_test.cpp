#include "fsys/dir.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <utime.h>

#include <ctime>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "fsys/shared_file.h"
#include "fsys/stale_temporaries.h"
#include "fsys/temp_name.h"
#include "support/golden.h"

namespace fcd {
namespace {

namespace fs = std::filesystem;
using test::listDir;
using test::readText;
using test::ScratchDir;

// Issue 11 (12): the folder swapped for a symlink mid-run sent the rest of the frames
// elsewhere. A Dir keeps naming the folder it opened.
TEST(Dir, KeepsWritingIntoTheFolderItOpenedWhenItsPathIsSwapped) {
  const ScratchDir root("dir");
  fs::create_directory(root / "out");
  fs::create_directory(root / "elsewhere");
  const Dir dir(root / "out");
  writeFileDurably(dir, "a.obj", "first");
  fs::rename(root / "out", root / "out.old");
  fs::create_directory_symlink(root / "elsewhere", root / "out");
  writeFileDurably(dir, "b.obj", "second");
  EXPECT_EQ(listDir(root / "out.old"), (std::vector<std::string>{"a.obj", "b.obj"}));
  EXPECT_TRUE(listDir(root / "elsewhere").empty());
}

TEST(Dir, ReadsAndStatsWithoutFollowingSymlinks) {
  const ScratchDir root("dir");
  std::ofstream(root / "secret") << "secret";
  fs::create_symlink(root / "secret", root / "link");
  const Dir dir(root.str());
  EXPECT_FALSE(dir.read("link")) << "a symlink is not a regular file here";
  EXPECT_TRUE(S_ISLNK(dir.stat("link")->st_mode));
  EXPECT_EQ(*dir.read("secret"), "secret");
  EXPECT_FALSE(dir.read("missing"));
  dir.remove("link");
  EXPECT_EQ(readText(root / "secret"), "secret");
  EXPECT_THROW(Dir(root / "secret"), Error);
  EXPECT_THROW(Dir(root / "missing"), Error);
}

void age(const std::string& path, std::time_t seconds) {
  const std::time_t t = std::time(nullptr) - seconds;
  const utimbuf times{t, t};
  ::utime(path.c_str(), &times);
}

// Issue 11 (8, 9): a manifest's temporary left by a kill was never removed, and PID-only names
// made a stale temporary of another container's PID 1 immortal.
TEST(StaleTemporaries, RemovesWhatDeadOrLongSilentRunsLeftOfAnyName) {
  const ScratchDir root("stale");
  const std::string mine = temporaryName("spot.0001.obj");
  const std::string dead_here = ".spot.obj.manifest.json.tmp-" + nodeId() + "-999999999-00000000";
  const std::string other_fresh = ".spot.0002.obj.tmp-0123456789abcdef-1-00000000";
  const std::string other_old = ".spot.obj.journal.tmp-0123456789abcdef-1-00000001";
  const std::string legacy_old = ".spot.manifest.json.tmp-1";
  for (const std::string& n : {mine, dead_here, other_fresh, other_old, legacy_old,
                               std::string("spot.0001.obj"), std::string(".spot.pc2.partial")})
    std::ofstream(root / n) << "x";
  age(root / other_old, 2 * kForeignTemporaryAge);
  age(root / legacy_old, 2 * kForeignTemporaryAge);
  removeStaleTemporaries(Dir(root.str()));
  std::vector<std::string> left = {mine, other_fresh, ".spot.pc2.partial", "spot.0001.obj"};
  std::sort(left.begin(), left.end());
  EXPECT_EQ(listDir(root.path()), left);
}

TEST(SharedFile, SizesOnceKeepsWhatItHoldsAndReplacesAPlantedSymlink) {
  const ScratchDir root("shared");
  std::ofstream(root / "precious") << "keep me";
  fs::create_symlink(root / "precious", root / ".c.pc2.partial");
  const Dir dir(root.str());
  bool created = false;
  {
    SharedFile f(dir, ".c.pc2.partial", 16, created);
    EXPECT_TRUE(created);
    f.writeAt(4, "abcd");
    EXPECT_TRUE(f.isCurrent());
  }
  EXPECT_EQ(readText(root / "precious"), "keep me");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(root / ".c.pc2.partial")));
  {
    SharedFile f(dir, ".c.pc2.partial", 16, created);
    EXPECT_FALSE(created) << "opened again, not made anew";
    EXPECT_EQ(f.readAt(4, 4), "abcd");
    EXPECT_EQ(f.readAt(12, 8).size(), 4u) << "short at the end";
  }
  {
    SharedFile f(dir, ".c.pc2.partial", 6, created);  // cut to another size: the head stays
    EXPECT_FALSE(created);
    EXPECT_EQ(f.readAt(4, 2), "ab");
    fs::remove(root / ".c.pc2.partial");
    std::ofstream(root / ".c.pc2.partial") << "other";
    EXPECT_FALSE(f.isCurrent()) << "another run replaced it";
  }
  fs::remove(root / ".c.pc2.partial");
  fs::create_directory(root / ".c.pc2.partial");
  EXPECT_THROW(SharedFile(dir, ".c.pc2.partial", 6, created), Error);
}

}  // namespace
}  // namespace fcd
