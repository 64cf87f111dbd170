// The motion warnings (issue 14) reach stderr once from `validate` and from `deform`, and a
// version-1 file with a version-2 motion field is refused with exit 65 naming version 2.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/golden.h"

namespace fcd {
namespace {

using test::runCli;
using test::testdata;

const char* kKeyOutside = R"j({"version": 2, "frames": {"start": 1, "end": 4},
  "channels": [{"target": "Tx(w)", "interpolation": "smooth", "keys": [
    {"frame": 1, "curve": {"degree": 1, "values": [0, 0.5]}},
    {"frame": 30, "curve": {"degree": 1, "values": [0, -0.5]}}]}]})j";

const std::string kWarning =
    "channel Tx(w): the key at frame 30 lies outside the output frames 1-4, which never reach it";

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(MotionCli, ValidateAndDeformWarnOnceNamingTheChannel) {
  const test::ScratchDir dir("motion_cli");
  std::ofstream(dir / "a.json") << kKeyOutside;
  const auto v = runCli({"validate", dir / "a.json"});
  EXPECT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(count(v.err, kWarning), 1u) << v.err;
  std::filesystem::create_directory(dir / "out");
  const auto d = runCli({"deform", dir / "a.json", testdata("meshes/cube.obj"), "-o", dir / "out"});
  EXPECT_EQ(d.code, 0) << d.err;
  EXPECT_EQ(count(d.err, kWarning), 1u) << d.err;
}

TEST(MotionCli, Version1RefusesSmoothKeys) {
  const test::ScratchDir dir("motion_cli_v1");
  std::string text = kKeyOutside;
  text.replace(text.find("\"version\": 2"), 12, "\"version\": 1");
  std::ofstream(dir / "a.json") << text;
  const auto v = runCli({"validate", dir / "a.json"});
  EXPECT_EQ(v.code, 65);
  EXPECT_NE(v.err.find("needs \"version\": 2"), std::string::npos) << v.err;
}

}  // namespace
}  // namespace fcd
