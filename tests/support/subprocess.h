// Running the real fcdeform binary as a child process under `timeout`, for the tests that need
// real exit statuses, real file descriptors and a bound on how long a run may take.
#pragma once

#include <string>
#include <vector>

namespace fcd::test {

struct ProcessResult {
  int code = -1;           // exit status; 124 when `timeout` had to stop it
  bool timed_out = false;  // the run did not finish within the bound
  std::string out, err;
};

// Runs FCD_BINARY with |args| (stdin from /dev/null), stopped after |timeout_seconds|.
ProcessResult runFcdeform(const std::vector<std::string>& args, int timeout_seconds = 10);

// runFcdeform, but when the tests run as root the program runs as the unprivileged user nobody
// (uid and gid 65534, no supplementary groups), so that file permissions bind it as they bind
// a user. When root cannot become nobody (a user namespace that does not map 65534), returns a
// result with |skip| saying why.
struct UnprivilegedResult : ProcessResult {
  std::string skip;
};
UnprivilegedResult runFcdeformUnprivileged(const std::vector<std::string>& args,
                                           int timeout_seconds = 10);

// The lines of |text| (a final line without '\n' counts).
std::vector<std::string> linesOf(const std::string& text);

}  // namespace fcd::test
