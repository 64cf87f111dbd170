// SIGINT and SIGTERM raise a flag that the library polls in every long step: it stops, removes
// its temporaries, leaves a journal that vouches for the whole frames, and the CLI exits
// 128 + the signal (130, 143). Until the run starts writing, there is nothing to clean up, so
// a signal ends the process at once (reading a large mesh cannot be polled inside the readers).
#pragma once

#include <atomic>
#include <string>

namespace fcd::cli {

// Installs the handlers (once) and returns the flag: 0, or the signal number received.
const std::atomic<int>* installStopHandlers();

// Until writingStarts(), a signal writes |line_int| or |line_term| (the error line the log
// would print) to stderr and exits 130 or 143 at once.
void exitAtOnceOnStop(const std::string& line_int, const std::string& line_term);
void writingStarts();

// Mesh files are read through a read-only mapping (core/file_read.h): should another process
// truncate one while it is read, or its device fail a read, the kernel raises SIGBUS. Installed
// once from main: it writes one line saying so and exits 66 (input unreadable), instead of a death
// by signal. Nothing has a final name that is half-written (outputs are renamed into place whole).
void installBusHandler();

}  // namespace fcd::cli
