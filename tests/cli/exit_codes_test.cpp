// One table of exit codes (core/exit_codes.h): README.md shows it, --help prints it, and every
// ErrorKind's code is in it; each subcommand's --help prints the rows that apply to it.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/exit_codes.h"
#include "support/golden.h"

namespace fcd::test {
namespace {

bool listed(int code) {
  for (const ExitCodeRow& row : kExitCodes) {
    std::istringstream codes{std::string(row.codes)};
    std::string one;
    while (std::getline(codes, one, ','))
      if (std::stoi(one) == code) return true;
  }
  return false;
}

TEST(ExitCodes, ReadmeTableIsTheOneTable) {
  std::ifstream in(std::string(FCD_SOURCE_DIR) + "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  std::string want = "| code | meaning |\n|---|---|\n";
  for (const ExitCodeRow& row : kExitCodes)
    want += "| " + std::string(row.codes) + " | " + std::string(row.meaning) + " |\n";
  EXPECT_NE(text.str().find("## Exit codes\n\n" + want + "\n"), std::string::npos)
      << "README.md's exit-code table differs from src/core/exit_codes.h; it should read:\n"
      << want;
}

TEST(ExitCodes, EveryErrorKindIsListed) {
  for (ErrorKind k :
       {ErrorKind::Usage, ErrorKind::DataInvalid, ErrorKind::InputMissing, ErrorKind::Internal,
        ErrorKind::OutOfMemory, ErrorKind::CannotCreate, ErrorKind::IoError})
    EXPECT_TRUE(listed(exitCode(k))) << exitCode(k);
  for (int code : {0, 1, 130, 143}) EXPECT_TRUE(listed(code)) << code;
}

TEST(ExitCodes, HelpPrintsEveryRow) {
  for (const char* command : {"--help"}) {
    std::vector<std::string> args;
    std::istringstream words(command);
    for (std::string w; words >> w;) args.push_back(w);
    const CliResult r = runCli(args);
    ASSERT_EQ(r.code, 0) << command;
    for (const ExitCodeRow& row : kExitCodes) {
      std::string meaning(row.meaning);
      std::erase(meaning, '`');
      EXPECT_NE(r.out.find(std::string(row.codes) + " "), std::string::npos) << row.codes;
      EXPECT_NE(r.out.find(meaning.substr(0, 30)), std::string::npos) << command << row.meaning;
    }
  }
}

// A subcommand lists the codes it can return, not all of them.
TEST(ExitCodes, SubcommandHelpListsOnlyItsRows) {
  for (const char* command :
       {"deform", "compare", "validate", "info", "schema", "formats", "plot", "preview"}) {
    const auto r = runCli({command, "--help"});
    ASSERT_EQ(r.code, 0) << command;
    const std::string footer = r.out.substr(r.out.find("Exit codes:"));
    for (const ExitCodeRow& row : kExitCodes) {
      const bool shown = footer.find("\n  " + std::string(row.codes) + " ") != std::string::npos;
      EXPECT_EQ(shown, row.appliesTo(command)) << command << " --help, exit " << row.codes;
    }
  }
  const auto r = runCli({"validate", "--help"});
  EXPECT_EQ(r.out.find("\n  73 "), std::string::npos) << "validate writes nothing";
  EXPECT_EQ(r.out.find("\n  1 "), std::string::npos) << "only compare returns 1";
}

}  // namespace
}  // namespace fcd::test
