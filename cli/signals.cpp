#include "signals.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace fcd::cli {

namespace {

std::atomic<int> g_stop_signal{0};
std::atomic<bool> g_exit_at_once{false};
// The lines a handler may write: fixed before the handler can read them.
char g_line_int[256], g_line_term[256];
static_assert(std::atomic<int>::is_always_lock_free, "the flag must be safe in a signal handler");
static_assert(std::atomic<bool>::is_always_lock_free, "the flag must be safe in a signal handler");

extern "C" void onStopSignal(int sig) {
  g_stop_signal.store(sig);
  if (g_exit_at_once.load()) {
    const char* line = sig == SIGINT ? g_line_int : g_line_term;
    ssize_t ignored = ::write(STDERR_FILENO, line, std::strlen(line));
    (void)ignored;
    ::_exit(128 + sig);
  }
}

void copyLine(char* to, const std::string& from) {
  const std::size_t n = std::min(from.size(), std::size_t{254});
  std::memcpy(to, from.data(), n);
  to[n] = '\n';
  to[n + 1] = '\0';
}

extern "C" void onBusSignal(int) {
  static const char kLine[] =
      "fcdeform: error: an input file could not be read while it was mapped (SIGBUS): another "
      "process truncated it, or its disk or network share failed; replace input files by "
      "renaming a new file over them, then run again\n";
  ssize_t ignored = ::write(STDERR_FILENO, kLine, sizeof kLine - 1);
  (void)ignored;
  ::_exit(66);
}

}  // namespace

void installBusHandler() {
  struct sigaction sa {};
  sa.sa_handler = onBusSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGBUS, &sa, nullptr);
}

const std::atomic<int>* installStopHandlers() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // A file-size limit or a closed pipe must fail a write (exit 74), not kill the process.
    std::signal(SIGXFSZ, SIG_IGN);
    std::signal(SIGPIPE, SIG_IGN);
    return true;
  }();
  (void)installed;
  return &g_stop_signal;
}

void exitAtOnceOnStop(const std::string& line_int, const std::string& line_term) {
  copyLine(g_line_int, line_int);
  copyLine(g_line_term, line_term);
  g_exit_at_once.store(true);
}

void writingStarts() {
  g_exit_at_once.store(false);
}

}  // namespace fcd::cli
