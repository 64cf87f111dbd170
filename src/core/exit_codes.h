// The one table of exit codes: --help prints it, README.md shows it (a test compares them),
// and every ErrorKind's code is in it (the same test). Each subcommand's --help prints the
// rows that name it (or "*").
#pragma once

#include <array>
#include <string_view>

namespace fcd {

struct ExitCodeRow {
  std::string_view codes;     // "65", or "130, 143" for one meaning with several codes
  std::string_view meaning;   // Markdown: `code` spans are printed plain by --help
  std::string_view commands;  // the subcommands that can return it, space-separated; "*": all

  bool appliesTo(std::string_view command) const {
    if (commands == "*") return true;
    for (std::size_t at = 0; at < commands.size();) {
      std::size_t end = commands.find(' ', at);
      if (end == std::string_view::npos) end = commands.size();
      if (commands.substr(at, end - at) == command) return true;
      at = end + 1;
    }
    return false;
  }
};

inline constexpr std::array<ExitCodeRow, 10> kExitCodes{{
    {"0", "success (`compare`: everything within tolerance)", "*"},
    {"1", "`compare`: a difference over the tolerance, a topology difference or a missing frame",
     "compare"},
    {"2", "bad command line", "*"},
    {"65", "invalid description or mesh data, or a limit exceeded",
     "deform compare validate info plot preview"},
    {"66", "input missing or unreadable", "deform compare validate info plot preview"},
    {"70", "internal error: a defect in fcdeform; please report it with the command line", "*"},
    {"71", "out of memory", "*"},
    {"73",
     "output cannot be created, or exists (use `--overwrite` or `--resume`), or the folder "
     "holds another job's output",
     "deform plot preview"},
    {"74", "I/O error while writing (disk full, file-size limit)", "deform plot preview"},
    {"130, 143", "interrupted by SIGINT, SIGTERM: complete frames stay, temporaries are removed",
     "deform"},
}};

}  // namespace fcd
