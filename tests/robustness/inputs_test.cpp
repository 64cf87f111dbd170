// Inputs and outputs that are not ordinary files: each a clear error with its exit code,
// nothing destroyed, nothing waiting. FIFOs and devices go through the real binary under a
// timeout, so that a run that would block fails the test instead of hanging it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/golden.h"
#include "support/subprocess.h"

namespace fcd::test {
namespace {

namespace fs = std::filesystem;

const std::string kTwist = testdata("anim/twist.json");
const std::string kCube = testdata("meshes/cube.obj");

// Asserts that |r| failed with |code| and one stderr line starting with |where| and holding
// |text|.
void expectError(const CliResult& r, int code, const std::string& where, const std::string& text) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(linesOf(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("fcdeform: error: " + where, 0), 0u) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
}

void expectError(const ProcessResult& r, int code, const std::string& where,
                 const std::string& text) {
  EXPECT_FALSE(r.timed_out);
  expectError(CliResult{r.code, r.out, r.err}, code, where, text);
}

bool isReadOnlyMount(const char* path) {
  struct statvfs vfs {};
  return ::statvfs(path, &vfs) == 0 && (vfs.f_flag & ST_RDONLY);
}

TEST(Inputs, MissingFiles) {
  const ScratchDir out("inputs");
  expectError(runCli({"deform", out / "nope.json", kCube, "-o", out.str()}), 66, out / "nope.json",
              "No such file or directory");
  expectError(runCli({"deform", kTwist, out / "nope.obj", "-o", out.str()}), 66, out / "nope.obj",
              "No such file or directory");
  expectError(runCli({"validate", ""}), 66, "(empty path)", "no file name given");
  EXPECT_TRUE(listDir(out.path()).empty());
}

TEST(Inputs, FoldersNamedLikeFiles) {
  const ScratchDir out("inputs");
  fs::create_directory(out / "mesh.obj");
  fs::create_directory(out / "anim.json");
  expectError(runCli({"deform", out / "anim.json", kCube, "-o", out.str()}), 66, out / "anim.json",
              "is a directory");
  expectError(runCli({"deform", kTwist, out / "mesh.obj", "-o", out.str()}), 66, out / "mesh.obj",
              "is a directory");
}

// Permissions do not stop root: as root (CI), the program runs as nobody for these two.
TEST(Inputs, UnreadableFile) {
  const ScratchDir out("inputs");
  fs::copy_file(kCube, out / "locked.obj");
  ASSERT_EQ(::chmod((out / "locked.obj").c_str(), 0), 0);
  if (::geteuid() == 0) {  // the -o folder is nobody's
    ASSERT_EQ(::chown(out.path().c_str(), 65534, 65534), 0);
  }
  const UnprivilegedResult r =
      runFcdeformUnprivileged({"deform", kTwist, out / "locked.obj", "-o", out.str()});
  if (!r.skip.empty()) GTEST_SKIP() << r.skip;
  expectError(r, 66, out / "locked.obj", "Permission denied");
  EXPECT_EQ(listDir(out.path()), (std::vector<std::string>{"locked.obj"}));
}

TEST(Inputs, FifoNamedLikeAMeshOrDescriptionDoesNotBlock) {
  const ScratchDir dir("inputs"), out("inputs-out");
  ASSERT_EQ(::mkfifo((dir / "mesh.obj").c_str(), 0644), 0);
  ASSERT_EQ(::mkfifo((dir / "anim.json").c_str(), 0644), 0);
  expectError(runFcdeform({"deform", kTwist, dir / "mesh.obj", "-o", out.str()}), 66,
              dir / "mesh.obj", "is not a regular file");
  expectError(runFcdeform({"deform", dir / "anim.json", kCube, "-o", out.str()}), 66,
              dir / "anim.json", "is not a regular file");
  expectError(runFcdeform({"validate", dir / "anim.json"}), 66, dir / "anim.json",
              "is not a regular file");
  EXPECT_TRUE(listDir(out.path()).empty());
}

TEST(Inputs, DevicesNamedLikeAMesh) {
  const ScratchDir dir("inputs"), out("inputs-out");
  fs::create_symlink("/dev/zero", dir / "zero.obj");
  expectError(runFcdeform({"deform", kTwist, dir / "zero.obj", "-o", out.str()}), 66,
              dir / "zero.obj", "is not a regular file");
  expectError(runFcdeform({"info", "/dev/zero", "--input-format", "obj"}), 66, "/dev/zero",
              "is not a regular file");
  expectError(runFcdeform({"validate", "/dev/urandom"}), 66, "/dev/urandom",
              "is not a regular file");
  EXPECT_TRUE(listDir(out.path()).empty());
}

TEST(Inputs, OutputOverTheInputIsRefusedAndTheInputSurvives) {
  const ScratchDir dir("inputs");
  fs::copy_file(kCube, dir / "cube.obj");
  fs::copy_file(kTwist, dir / "twist.json");
  const std::string before = readText(dir / "cube.obj");
  expectError(runCli({"deform", dir / "twist.json", dir / "cube.obj", "-o", dir.str(), "--name",
                      "cube.obj", "--frames", "3", "--overwrite"}),
              73, dir / "cube.obj", "overwrite the input");
  expectError(runCli({"deform", dir / "twist.json", dir / "cube.obj", "-o", dir.str(), "--name",
                      "twist.json", "--format", "obj", "--frames", "3", "--overwrite"}),
              73, dir / "twist.json", "overwrite the input");
  // The same file reached through a symlink in the output folder, and through a hard link.
  const ScratchDir out("inputs-out");
  fs::create_symlink(dir / "cube.obj", out / "cube.0003.obj");
  expectError(runCli({"deform", dir / "twist.json", dir / "cube.obj", "-o", out.str(), "--frames",
                      "3", "--overwrite"}),
              73, out / "cube.0003.obj", "overwrite");
  fs::remove(out / "cube.0003.obj");
  fs::create_hard_link(dir / "cube.obj", out / "cube.0003.obj");
  expectError(runCli({"deform", dir / "twist.json", dir / "cube.obj", "-o", out.str(), "--frames",
                      "3", "--overwrite"}),
              73, out / "cube.0003.obj", "overwrite");
  EXPECT_EQ(readText(dir / "cube.obj"), before);
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"cube.obj", "twist.json"}));
}

TEST(Inputs, OutputFolderMissingOrNotAFolder) {
  const ScratchDir dir("inputs");
  expectError(runCli({"deform", kTwist, kCube, "-o", dir / "missing"}), 73, dir / "missing",
              "does not exist");
  std::ofstream(dir / "file") << "x";
  expectError(runCli({"deform", kTwist, kCube, "-o", dir / "file"}), 73, dir / "file",
              "not a folder");
  expectError(runCli({"deform", kTwist, kCube, "-o", ""}), 73, "-o", "no output folder given");
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"file"}));
}

TEST(Inputs, OutputFolderUnwritable) {
  const ScratchDir dir("inputs");
  fs::create_directory(dir / "locked");
  ASSERT_EQ(::chmod((dir / "locked").c_str(), 0555), 0);
  const UnprivilegedResult r =
      runFcdeformUnprivileged({"deform", kTwist, kCube, "-o", dir / "locked"});
  if (!r.skip.empty()) GTEST_SKIP() << r.skip;
  expectError(r, 73, dir / "locked", "not writable");
  EXPECT_TRUE(listDir(dir / "locked").empty());
  // A read-only mount stops root too (/sys in many containers).
  if (isReadOnlyMount("/sys"))
    expectError(runCli({"deform", kTwist, kCube, "-o", "/sys"}), 73, "/sys", "read-only");
}

TEST(Inputs, ExistingOutputsAreKeptUnlessOverwriteAndNeverReplacedIfNotFiles) {
  const ScratchDir out("inputs");
  std::ofstream(out / "cube.0002.obj") << "mine";
  expectError(runCli({"deform", kTwist, kCube, "-o", out.str(), "--frames", "1-3"}), 73,
              out / "cube.0002.obj", "output exists (use --overwrite");
  EXPECT_EQ(listDir(out.path()), (std::vector<std::string>{"cube.0002.obj"}));
  EXPECT_EQ(readText(out / "cube.0002.obj"), "mine");

  fs::remove(out / "cube.0002.obj");
  fs::create_directory(out / "cube.0002.obj");
  ASSERT_EQ(::mkfifo((out / "cube.0003.obj").c_str(), 0644), 0);
  expectError(runCli({"deform", kTwist, kCube, "-o", out.str(), "--frames", "1-3", "--overwrite"}),
              73, out / "cube.0002.obj", "taken by a folder");
  fs::remove(out / "cube.0002.obj");
  expectError(runCli({"deform", kTwist, kCube, "-o", out.str(), "--frames", "1-3", "--overwrite"}),
              73, out / "cube.0003.obj", "taken by a folder, FIFO");
  EXPECT_EQ(listDir(out.path()), (std::vector<std::string>{"cube.0003.obj"}));
}

TEST(Inputs, ErrorIsOneLineEvenWhenTheFileNameHasALineBreak) {
  const ScratchDir dir("inputs"), out("inputs-out");
  std::ofstream(dir / "two\nlines.obj") << "";
  const CliResult r = runCli({"deform", kTwist, dir / "two\nlines.obj", "-o", out.str()});
  EXPECT_EQ(r.code, 65);
  EXPECT_EQ(linesOf(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("two lines.obj: the mesh has no vertices"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fcd::test
