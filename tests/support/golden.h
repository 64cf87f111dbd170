// Shared helpers for tests: test data paths, scratch folders, running the CLI in-process, and
// golden-file comparison with a tolerance (set FCD_REGENERATE_GOLDEN=1 to rewrite goldens).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/vec.h"

namespace fcd::test {

std::string testdata(const std::string& relative);

// A fresh, empty folder under the system temp dir, removed when the object dies.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag);
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct CliResult {
  int code = 0;
  std::string out, err;
};
CliResult runCli(const std::vector<std::string>& args);

// Names of the files in |dir|, sorted.
std::vector<std::string> listDir(const std::filesystem::path& dir);

std::string readText(const std::string& path);

// The "v x y z" positions of an OBJ file, in order (read with tinyobjloader, not our reader).
std::vector<Vec3> objPositions(const std::string& path);

// Compares |actual_path| with the golden file |golden_path| position by position within
// |tolerance|; empty string when they agree, else a message naming the first difference.
// With FCD_REGENERATE_GOLDEN=1 in the environment the golden file is rewritten instead.
std::string compareWithGolden(const std::string& actual_path, const std::string& golden_path,
                              double tolerance);

}  // namespace fcd::test
