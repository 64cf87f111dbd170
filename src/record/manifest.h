// The manifest of an output: OUT_DIR/<stem>.<format>.manifest.json records the job (tool
// version, input checksums, the options that change output) and, per frame, the file's name,
// size and checksum; for a point cache also where the frame's bytes lie in the file, and the
// whole file's checksum once it is complete. It holds nothing that differs between a chunked
// and a whole run (no times, hosts, chunks), so N chunks give the bytes one run gives.
// While runs are going, the frames they finish are in the journal beside it (journal.h).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fcd {

struct ManifestEntry {
  double frame = 0;
  std::string file;  // name inside the folder
  std::uint64_t bytes = 0;
  std::string checksum;                 // XXH64 of the bytes, 16 hex digits (xxhsum -H1)
  std::optional<std::uint64_t> offset;  // where the frame's bytes start in a sequence file
};

struct Manifest {
  std::string tool_version;  // empty: no job recorded
  std::string mesh_name, mesh_checksum;
  std::string animation_name, animation_checksum;
  std::map<std::string, std::string> options;  // the options that change output bytes
  std::vector<ManifestEntry> frames;           // sorted by frame
  std::optional<ManifestEntry> complete;       // a sequence file, once it is whole

  // Two manifests describe the same job when everything but the frames agrees.
  bool sameJob(const Manifest& other) const;
  // What differs between the jobs of |this| (found) and |other| (this run), in words, for an
  // error message: "the description taper_twist.json (checksum ...)"; empty when none.
  std::string differenceFrom(const Manifest& other) const;
  const ManifestEntry* find(double frame) const;
};

// "<stem>.<format>.manifest.json": one per output kind, so an OBJ sequence and a PC2 of one
// mesh can share a folder.
std::string manifestNameFor(const std::string& stem, const std::string& format);

// Throws fcd::Error (DataInvalid) naming |label| when |text| is not a manifest.
Manifest parseManifest(const std::string& text, const std::string& label);
std::string manifestToJson(const Manifest& m);

}  // namespace fcd
