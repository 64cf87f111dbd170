// The one table of exit codes: --help prints it, README.md shows it (a test compares them),
// and every ErrorKind's code is in it (the same test).
#pragma once

#include <array>
#include <string_view>

namespace fcd {

struct ExitCodeRow {
  std::string_view codes;    // "65", or "130, 143" for one meaning with several codes
  std::string_view meaning;  // Markdown: `code` spans are printed plain by --help
};

inline constexpr std::array<ExitCodeRow, 10> kExitCodes{{
    {"0", "success (`compare`: everything within tolerance)"},
    {"1", "`compare`: a difference over the tolerance, a topology difference or a missing frame"},
    {"2", "bad command line"},
    {"65", "invalid description or mesh data, or a limit exceeded"},
    {"66", "input missing or unreadable"},
    {"70", "internal error: a defect in fcdeform; please report it with the command line"},
    {"71", "out of memory"},
    {"73",
     "output cannot be created, or exists (use `--overwrite` or `--resume`), or the folder "
     "holds another job's output"},
    {"74", "I/O error while writing (disk full, file-size limit)"},
    {"130, 143", "interrupted by SIGINT, SIGTERM: complete frames stay, temporaries are removed"},
}};

}  // namespace fcd
