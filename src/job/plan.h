// The first step of `fcdeform deform`: read and check everything a run needs, and name every
// file it will write, before a byte is written.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "fsys/dir.h"
#include "job/deform_job.h"
#include "mesh/mesh.h"
#include "record/manifest.h"

namespace fcd {

struct JobPlan {
  Animation anim;
  Mesh rest;              // with normal slots as --normals wants them
  bool analytic = false;  // normals transformed by the Jacobians
  const FormatDescriptor* out = nullptr;
  FormatOptions options;  // every option of |out|: the run's values, else the defaults
  bool to_stdout = false, sequence = false;
  std::string stem, ext;
  FrameRange range;  // the frames as one range (a sequence file's); a list's span otherwise
  std::vector<double> all_frames;  // the job's frames, increasing
  std::vector<double> frames;      // this run's part of it (a chunk)
  // File names in the output folder: one per frame of |frames|, or the one sequence file.
  std::vector<std::string> names;
  std::unique_ptr<Dir> dir;   // the output folder, opened once; null for standard output
  Manifest identity;          // the job as its manifest records it
  std::string manifest_name;  // empty: no manifest (--no-manifest, stdout)
};

// Throws fcd::Error for anything wrong with the options, the description or the mesh.
JobPlan planJob(const DeformOptions& options, const FormatRegistry& registry, Diagnostics& diag);

}  // namespace fcd
