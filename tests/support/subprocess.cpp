#include "support/subprocess.h"

#include <fcntl.h>
#include <grp.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>

#include <sstream>

#include "support/golden.h"

extern char** environ;

namespace fcd::test {

namespace {

// fcdeform with |args| under timeout(1), which kills it after |timeout_seconds| (and 2 more).
std::vector<std::string> timeoutCommand(const std::vector<std::string>& args,
                                        int timeout_seconds) {
  std::vector<std::string> argv = {"timeout", "-k", "2", std::to_string(timeout_seconds),
                                   FCD_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

// A null-terminated argv over |args|, which must outlive it.
std::vector<char*> pointersTo(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

// The exit code (128 + signal when killed) and the output of a finished child.
void collect(int status, const std::string& out_path, const std::string& err_path,
             ProcessResult& r) {
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.timed_out = r.code == 124 || r.code == 137;
  r.out = readText(out_path);
  r.err = readText(err_path);
}

}  // namespace

ProcessResult runFcdeform(const std::vector<std::string>& args, int timeout_seconds) {
  const ScratchDir io("proc");
  const std::string out_path = io / "stdout", err_path = io / "stderr";
  std::vector<std::string> argv_s = timeoutCommand(args, timeout_seconds);
  const std::vector<char*> argv = pointersTo(argv_s);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  ProcessResult r;
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "timeout", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    r.err = "cannot start timeout";
    return r;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  collect(status, out_path, err_path, r);
  return r;
}

UnprivilegedResult runFcdeformUnprivileged(const std::vector<std::string>& args,
                                           int timeout_seconds) {
  UnprivilegedResult r;
  if (::geteuid() != 0) {
    static_cast<ProcessResult&>(r) = runFcdeform(args, timeout_seconds);
    return r;
  }
  constexpr uid_t kNobody = 65534;
  const ScratchDir io("proc");
  const std::string out_path = io / "stdout", err_path = io / "stderr";
  std::vector<std::string> argv_s = timeoutCommand(args, timeout_seconds);
  const std::vector<char*> argv = pointersTo(argv_s);
  // The child reports a failure to become nobody (or to start) through this pipe; exec closes it.
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    r.err = "cannot create a pipe";
    return r;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls from here to exec.
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int step = 0;
    if (in < 0 || out < 0 || err < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 ||
        ::dup2(err, 2) < 0)
      step = 1;
    else if (::setgroups(0, nullptr) != 0 || ::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)
      step = 2;
    else if (::getuid() != kNobody || ::setuid(0) == 0)  // dropped for good
      step = 3;
    if (step == 0) {
      ::execvp("timeout", argv.data());
      step = 4;
    }
    const int codes[2] = {step, errno};
    [[maybe_unused]] const ssize_t n = ::write(report[1], codes, sizeof codes);
    ::_exit(127);
  }
  ::close(report[1]);
  if (pid < 0) {
    ::close(report[0]);
    r.err = "cannot fork";
    return r;
  }
  int codes[2] = {0, 0};
  const ssize_t got = ::read(report[0], codes, sizeof codes);
  ::close(report[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (got == static_cast<ssize_t>(sizeof codes)) {
    static const char* const what[] = {"", "redirect the output", "become nobody (uid 65534)",
                                       "drop root for good", "start timeout"};
    r.skip = std::string("running as root, and the test process could not ") + what[codes[0]] +
             ": " + std::strerror(codes[1]);
    return r;
  }
  collect(status, out_path, err_path, r);
  return r;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace fcd::test
