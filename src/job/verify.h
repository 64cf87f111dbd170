// Checking that bytes on disk are what the journal says: how --resume decides what is whole.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "record/manifest.h"

namespace fcd {

class Dir;

struct FileSum {
  std::uint64_t bytes = 0;
  std::string checksum;
};

// The size and XXH64 of the regular file |name| (never through a symlink), read in pieces;
// nullopt when it is missing or not a regular file. Polls |cancel| between pieces.
std::optional<FileSum> sumFile(const Dir& dir, const std::string& name,
                               const std::atomic<int>* cancel);

// Whether the |bytes| bytes at |offset| of the regular file |name| (never through a symlink)
// have the XXH64 |checksum|: how a frame of a point cache is checked.
bool bytesMatch(const Dir& dir, const std::string& name, std::uint64_t offset, std::uint64_t bytes,
                const std::string& checksum);

// Whether the file |entry| names holds exactly its bytes.
bool fileMatches(const Dir& dir, const ManifestEntry& entry, const std::atomic<int>* cancel);

}  // namespace fcd
