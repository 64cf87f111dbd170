// SIGINT and SIGTERM only raise a flag: the library stops between frames, removes its
// temporaries and the CLI exits 128 + the signal (130, 143).
#pragma once

#include <atomic>

namespace fcd::cli {

// Installs the handlers (once) and returns the flag: 0, or the signal number received.
const std::atomic<int>* installStopHandlers();

}  // namespace fcd::cli
