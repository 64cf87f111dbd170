// Reading input files: only regular files, checked before they are opened, so that a FIFO or
// a device named like a mesh never blocks the run.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace fcd {

// Throws fcd::Error (InputMissing) when |path| is missing, not a regular file or unreadable,
// and (DataInvalid) when it is larger than |max_bytes|.
void requireRegularFile(const std::string& path);
std::string readFile(const std::string& path, std::uint64_t max_bytes = 1ull << 34);

// The XXH64 hash (seed 0) of |data| as 16 hex digits, as `xxhsum -H1` prints it: a fast
// content checksum for manifests.
std::string checksumHex(std::string_view data);

}  // namespace fcd
