// Every malformed input in testdata/bad/ through the real binary: the documented exit code,
// one line on stderr naming the file and the problem, no output or temporary file left, and
// the run finished within the timeout (a hang fails as exit 124).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "support/golden.h"
#include "support/subprocess.h"

namespace fcd::test {
namespace {

namespace fs = std::filesystem;

struct BadCase {
  std::string file;  // relative to testdata/bad
  int code = 0;
  std::string message;
};

// gtest prints the parameter in test names and failures: the file says it all.
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.file;
}

std::vector<BadCase> loadTable() {
  std::ifstream in(testdata("bad/expected.tsv"));
  std::vector<BadCase> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    BadCase c;
    std::string code;
    std::getline(row, c.file, '\t');
    std::getline(row, code, '\t');
    std::getline(row, c.message);
    c.code = std::stoi(code);
    cases.push_back(c);
  }
  return cases;
}

TEST(BadCorpus, TableListsEveryFile) {
  std::set<std::string> listed, present;
  for (const BadCase& c : loadTable()) EXPECT_TRUE(listed.insert(c.file).second) << c.file;
  const fs::path root = testdata("bad");
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().filename() != "expected.tsv")
      present.insert(fs::relative(e.path(), root).string());
  EXPECT_EQ(listed, present) << "every file in testdata/bad/ needs a row in expected.tsv";
  EXPECT_GE(listed.size(), 50u);
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, FailsCleanlyWithItsExitCode) {
  const BadCase& c = GetParam();
  const ScratchDir out("bad");
  const std::string bad = testdata("bad/" + c.file);
  const bool description = fs::path(c.file).extension() == ".json";
  const std::string anim = description ? bad : testdata("anim/twist.json");
  const std::string mesh = description ? testdata("meshes/cube.obj") : bad;
  const ProcessResult r = runFcdeform({"deform", anim, mesh, "-o", out.str()});

  EXPECT_FALSE(r.timed_out) << c.file << " did not finish within the timeout";
  EXPECT_EQ(r.code, c.code) << r.err;
  const std::vector<std::string> lines = linesOf(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("fcdeform: error: " + bad, 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(c.message), std::string::npos)
      << lines[0] << "\nexpected to contain: " << c.message;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(listDir(out.path()).empty()) << "left files behind";
}

std::string caseName(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.file;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(loadTable()), caseName);

}  // namespace
}  // namespace fcd::test
