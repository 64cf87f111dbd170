// What a run would do with each of its files, decided by the output target's open() logic
// (output_target.h) and reported by `fcdeform deform --dry-run` (planDeform in deform_job.h).
#pragma once

#include <string>
#include <vector>

namespace fcd {

enum class OutputAction {
  New,      // not in the folder: written
  Replace,  // in the folder and written over (--overwrite, or --resume with no record of it)
  Damaged,  // --resume: the manifest's record does not match the bytes; written again
  Missing,  // the manifest records it but it is gone; written again
  Skip,     // --resume: whole (size and checksum match the manifest's record); left alone
};

// "new", "replace", "damaged", "missing", "skip".
const char* actionName(OutputAction action);

struct PlannedFrame {
  double frame = 0;
  OutputAction action = OutputAction::New;
};

struct PlannedOutput {
  std::string file;            // its path; "-" for standard output
  std::vector<double> frames;  // the frames of this run it holds (a sequence file: all of them)
  OutputAction action = OutputAction::New;
  std::string reason;  // why, in words
  // A point cache: what becomes of each of this run's frames in it (which it fills).
  std::vector<PlannedFrame> fill;
};

}  // namespace fcd
