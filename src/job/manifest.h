// The manifest of an output folder: OUT_DIR/<stem>.manifest.json records what made the files
// (tool version, input checksums, the options that change output) and, per frame, the file's
// name, size and checksum. It is what --resume trusts, and what `compare` can read.
// It holds nothing that differs between a chunked and a whole run (no times, hosts, chunks),
// so N chunks merged give the bytes one run gives.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fcd {

struct ManifestEntry {
  int frame = 0;
  std::string file;  // name inside the folder
  std::uint64_t bytes = 0;
  std::string checksum;  // XXH64 of the file's bytes, 16 hex digits (xxhsum -H1)
};

struct Manifest {
  std::string tool_version;
  std::string mesh_name, mesh_checksum;
  std::string animation_name, animation_checksum;
  std::map<std::string, std::string> options;  // the options that change output bytes
  std::vector<ManifestEntry> frames;           // sorted by frame

  // Two manifests describe the same job when everything but the frame list agrees.
  bool sameJob(const Manifest& other) const;
  const ManifestEntry* find(int frame) const;
};

std::string manifestPathFor(const std::string& out_dir, const std::string& stem);

// Reads a manifest; nullopt when |path| does not exist. Throws fcd::Error (DataInvalid) when it
// exists but is not a manifest.
std::optional<Manifest> readManifest(const std::string& path);
std::string manifestToJson(const Manifest& m);

// An exclusive flock on a folder (no lock file is left behind): what makes concurrent chunks'
// read-modify-write of their manifest safe.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

// |run| merged into |old|: entries of the same job are kept (|run|'s win), a different job's
// are dropped.
Manifest mergedManifest(const std::optional<Manifest>& old, const Manifest& run);

// Merges |run| into the manifest at |path| under a FolderLock, so that concurrent chunks each
// add their frames. Written atomically. Throws fcd::Error (CannotCreate / IoError).
void mergeManifest(const std::string& path, const Manifest& run);

// readManifest, with a damaged manifest read as none (it is then replaced).
std::optional<Manifest> readManifestOrNone(const std::string& path);

}  // namespace fcd
