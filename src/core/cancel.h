// Stopping a run: a signal handler sets a flag, and every long step polls it through here, so
// that SIGINT and SIGTERM end a run within a fraction of a second wherever it is.
#pragma once

#include <atomic>
#include <string>

#include "core/error.h"

namespace fcd {

// Throws fcd::Error (Interrupted) once |flag| (may be null) holds a signal number.
inline void throwIfCancelled(const std::atomic<int>* flag) {
  if (flag && flag->load(std::memory_order_relaxed) != 0)
    fail(ErrorKind::Interrupted, "", "interrupted by signal " + std::to_string(flag->load()));
}

}  // namespace fcd
