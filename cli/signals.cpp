#include "signals.h"

#include <csignal>

namespace fcd::cli {

namespace {

std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the flag must be safe in a signal handler");

extern "C" void onStopSignal(int sig) {
  g_stop_signal.store(sig);
}

}  // namespace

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

}  // namespace fcd::cli
