// `fcdeform deform` as a library call: read and check everything, then write every frame.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "anim/frame_spec.h"
#include "core/diagnostics.h"
#include "deform/kernel_simd.h"
#include "deform/normals.h"
#include "io/format.h"
#include "job/planned_output.h"

namespace fcd {

struct Chunk {
  int index = 1;  // 1-based
  int count = 1;
};

struct DeformOptions {
  std::string animation_path;                  // "-" with animation_bytes for standard input
  std::optional<std::string> animation_bytes;  // the description, when it comes from no file
  std::string mesh_path;                       // "-" with mesh_bytes for standard input
  std::optional<std::string> mesh_bytes;       // the mesh's bytes when they do not come from a file
  std::string out_dir;                         // "-" writes the single frame to |stdout_sink|
  std::ostream* stdout_sink = nullptr;
  // Overrides the description's range: any frames for a per-frame format, evenly spaced ones
  // (one range) for a sequence file.
  std::optional<FrameSelection> frames;
  std::optional<Chunk> chunk;  // the part of the frames this run writes
  NormalsMode normals = NormalsMode::Analytic;
  FormatOptions format_options;  // the writer options given; the rest keep their defaults
  std::string name_pattern;      // empty: defaultNamePattern()
  std::string format;            // writer; empty: the name pattern's extension, else "obj"
  std::string input_format;      // reader; empty: the mesh's extension
  bool overwrite = false;        // replace existing outputs, or another job's, instead of refusing
  bool resume = false;           // skip frames the manifest vouches for (checked); write the rest
  bool manifest = true;          // keep OUT_DIR/<stem>.<format>.manifest.json
  // Flush a point cache or glb to disk before its rename into place, so that a finished job
  // also survives a power loss (a kill never needs it: docs/robustness.md).
  bool durable = false;
  int threads = 0;  // 0: one per core
  // The kernel path (deform/kernel_simd.h); every path writes the same bytes. The CLI takes it
  // from FCD_KERNEL, to rule the vector kernels in or out when something looks wrong.
  KernelPath kernel = KernelPath::automatic;
  // Set (by a signal handler) to stop; the run then throws ErrorKind::Interrupted.
  const std::atomic<int>* cancel = nullptr;
  // Called once everything is read and checked, before the first file is touched.
  std::function<void()> before_writing;
};

struct FrameWritten {
  double frame = 0;
  std::string path;
  std::size_t bytes = 0;
  double seconds = 0;     // compute, encode and write
  bool skipped = false;   // --resume found it complete
  std::size_t total = 0;  // frames in this run
};

// Frames this run wrote that follow each other in the run's range, and the files they went to.
struct WrittenRun {
  double first = 0, last = 0;
  std::string first_file, last_file;
};

struct DeformResult {
  std::vector<std::string> files;   // files completed by this run
  std::vector<WrittenRun> written;  // the frames written, as runs
  std::size_t vertices = 0, faces = 0, frames = 0, skipped = 0;
  bool sequence = false;  // one file for the whole sequence
  std::string manifest;   // its path, or empty
};

// What a run would do (`deform --dry-run`): every file it would write or skip, and why.
struct DryRunResult {
  std::vector<PlannedOutput> outputs;  // in the order the run would write them
  std::size_t vertices = 0, faces = 0, frames = 0;
  bool sequence = false;  // one file for the whole sequence
  std::string manifest;   // its path, or empty
};

using FrameCallback = std::function<void(const FrameWritten&)>;

// The frames of |range| that chunk |chunk| covers: the I-th of N contiguous, nearly equal
// pieces. Throws fcd::Error (Usage) for a chunk outside 1..N.
std::vector<double> chunkFrames(const std::vector<double>& frames, const Chunk& chunk);

// Throws fcd::Error. Everything is checked before the first frame is written; a failure
// leaves whole files only, and a manifest that vouches for them.
DeformResult runDeform(const DeformOptions& options, const FormatRegistry& registry,
                       Diagnostics& diag, const FrameCallback& on_frame = {});

// Checks everything runDeform checks before writing (the description, the mesh, the folder,
// the names, collisions, the manifest and --resume's checksums) and says what it would do with
// each file, deciding as the run does (OutputTarget::survey). Writes nothing: no file, no
// temporary, no record; the folder lock is taken while the record is read. Throws the
// fcd::Error the run would throw before its first frame.
DryRunResult planDeform(const DeformOptions& options, const FormatRegistry& registry,
                        Diagnostics& diag);

}  // namespace fcd
