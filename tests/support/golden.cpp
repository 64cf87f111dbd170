#include "support/golden.h"

#include <tiny_obj_loader.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "app.h"

namespace fcd::test {

namespace fs = std::filesystem;

std::string testdata(const std::string& relative) {
  return (fs::path(FCD_TESTDATA) / relative).string();
}

ScratchDir::ScratchDir(const std::string& tag) {
  std::random_device rd;
  path_ = fs::temp_directory_path() /
          ("fcd-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

CliResult runCli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  CliResult r;
  r.code = fcd::cli::run(args, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Vec3> objPositions(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) return {};
  const auto& v = reader.GetAttrib().vertices;
  std::vector<Vec3> out;
  for (size_t i = 0; i + 2 < v.size(); i += 3) out.push_back({v[i], v[i + 1], v[i + 2]});
  return out;
}

std::string compareWithGolden(const std::string& actual_path, const std::string& golden_path,
                              double tolerance) {
  if (const char* regen = std::getenv("FCD_REGENERATE_GOLDEN"); regen && std::string(regen) == "1") {
    fs::create_directories(fs::path(golden_path).parent_path());
    fs::copy_file(actual_path, golden_path, fs::copy_options::overwrite_existing);
    return "";
  }
  if (!fs::exists(golden_path)) return "golden file " + golden_path + " is missing";
  const auto a = objPositions(actual_path), g = objPositions(golden_path);
  if (a.size() != g.size())
    return actual_path + ": " + std::to_string(a.size()) + " vertices, golden has " +
           std::to_string(g.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(std::fabs(a[i][k] - g[i][k]) <= tolerance))
        return actual_path + ": vertex " + std::to_string(i + 1) + " differs from the golden by " +
               std::to_string(std::fabs(a[i][k] - g[i][k]));
  return "";
}

}  // namespace fcd::test
