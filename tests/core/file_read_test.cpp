// A mapped file holds the file's bytes, refuses what readFile refuses, and reads the same
// bytes again after release has given pages back.
#include "core/file_read.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace fcd {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("fcd_file_read_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string written(const std::string& name, const std::string& bytes) {
  const std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(MappedFile, HoldsTheBytesAndReadsThemBackAfterRelease) {
  std::string bytes;
  for (int i = 0; i < 300000; ++i) bytes += static_cast<char>('a' + (i * 7) % 26);
  const std::string path = written("big", bytes);
  {
    const MappedFile file(path, 1 << 20);
    ASSERT_EQ(file.bytes(), bytes);
    file.release(file.bytes().substr(5000, 200000));
    file.release(file.bytes());
    file.release("elsewhere");  // not its bytes: nothing happens
    EXPECT_EQ(file.bytes(), bytes);
  }
  std::filesystem::remove(path);
}

TEST(MappedFile, RefusesWhatReadFileRefuses) {
  const std::string empty = written("empty", "");
  EXPECT_EQ(MappedFile(empty, 10).bytes(), "");
  const std::string big = written("toolarge", "0123456789a");
  try {
    MappedFile(big, 10);
    ADD_FAILURE() << "a file past the limit was mapped";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  }
  try {
    MappedFile(tempPath("missing"), 10);
    ADD_FAILURE() << "a missing file was mapped";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InputMissing);
  }
  try {
    MappedFile(std::filesystem::temp_directory_path().string(), 10);
    ADD_FAILURE() << "a directory was mapped";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InputMissing);
  }
  std::filesystem::remove(empty);
  std::filesystem::remove(big);
}

}  // namespace
}  // namespace fcd
