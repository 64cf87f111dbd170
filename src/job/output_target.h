// Where a run's frames go: an interface with one implementation per kind of output, so that
// the frame loop (frame_loop.h) reads the same for all of them.
//
//   per-frame files   frame_files_target.cpp   a file per frame, renamed into place
//   standard output   stdout_target.cpp        the one frame of -o -
//   point cache       point_cache_target.cpp   one file with a place per frame, which the
//                                              chunks of a job fill together
//   whole file        whole_file_target.cpp    one file written once every frame is in (glb)
//
// open(), survey(), finish() and abandon() are called on the run's main thread; encode() on
// worker threads, several at once; publish() on a worker thread too, but one call at a time,
// in frame order (frame_loop.cpp passes the turn from frame to frame).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/checksum.h"
#include "core/memory_pages.h"
#include "core/vec.h"
#include "fsys/atomic_file.h"
#include "io/format.h"
#include "job/planned_output.h"

namespace fcd {

class Dir;
struct DeformOptions;
struct JobPlan;

// One frame on its way out: computed by the frame loop, encoded by the target.
struct FrameSlot {
  std::size_t index = 0;  // into JobPlan::frames
  double frame = 0;
  // On huge pages from their first byte to their last: a 4 KB fault per page of a fresh
  // frame's arrays is part of the time before the first frame.
  PageArray<Vec3> positions, normals;
  PageArray<Mat3> jacobians;
  std::vector<Vec3> run;  // the positions of a run of vertices, when the target takes runs
  std::string bytes;      // the frame's bytes when they are held (stdout, caches)
  std::unique_ptr<AtomicFile> file;  // a frame file written and closed, not yet published
  std::uint64_t size = 0;
  std::string checksum;
  std::unique_ptr<Checksum> sum;  // of the bytes encoded so far, while encoded in runs
  double seconds = 0;
  bool spare_core = false;  // a core would idle while this frame is encoded (a lone frame)
};

class OutputTarget {
 public:
  virtual ~OutputTarget() = default;
  // Before any frame: checks what exists, records the job, and says which of the plan's
  // frames are whole already (for --resume; verified against their checksums).
  virtual std::vector<bool> open() = 0;
  // What open() would find, decided by the same code, without writing anything (no record,
  // no temporary, no stale temporary removed): each file of the plan and what the run would
  // do with it. Throws the errors open() throws (an output in the way, another job's folder).
  virtual std::vector<PlannedOutput> survey() = 0;
  // On a worker thread, several at once: encodes |slot|'s frame (into a temporary file or
  // its bytes). May throw; the frame is then not published.
  virtual void encode(FrameSlot& slot) = 0;
  // Whether the target can take a frame's positions a run of vertices at a time instead
  // (beginRuns, encodeRun for each run in order from vertex 0 to the last, endRuns, in place
  // of encode()), never reading the slot's positions or normals: then no frame's positions
  // need be held whole (236 MB at 10M vertices, fresh memory per worker that the kernel must
  // clear, written and read back from memory every frame), each run is encoded and summed
  // while it is in the cache, and the bytes are those encode() gives.
  virtual bool encodesRuns() const { return false; }
  virtual void beginRuns(FrameSlot&) {}
  virtual void encodeRun(FrameSlot&, std::size_t /*first vertex*/, std::span<const Vec3>) {}
  virtual void endRuns(FrameSlot&) {}
  // Makes the encoded frames part of the output and records them in the journal.
  virtual void publish(const std::vector<FrameSlot*>& slots) = 0;
  // After the last frame: completes the output. Returns the files it completed.
  virtual std::vector<std::string> finish() = 0;
  // After an error: leaves whole files and a readable manifest behind. Never throws.
  virtual void abandon() noexcept = 0;
};

// The target for |plan|'s output; |dir| is null for standard output.
std::unique_ptr<OutputTarget> makeOutputTarget(const JobPlan& plan, const DeformOptions& options,
                                               const Dir* dir, Diagnostics& diag);

// The view of |slot|'s frame at |fps|.
FrameView frameView(const FrameSlot& slot, double fps);

}  // namespace fcd
