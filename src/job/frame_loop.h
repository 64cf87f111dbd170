// The frames of a run, computed and encoded side by side (one frame per worker) and handed to
// the output target one at a time, in frame order, each as soon as the one before it is.
#pragma once

#include <functional>
#include <vector>

#include "job/deform_job.h"
#include "job/output_target.h"
#include "job/plan.h"

namespace fcd {

// Writes the plan's frames whose indices are in |todo| through |target|. A frame that failed
// stops the run (its error is rethrown), but the frames under way beside it that succeeded
// are published first. |on_written| hears of each frame published, in order.
void runFrameLoop(const JobPlan& plan, const DeformOptions& options,
                  const std::vector<std::size_t>& todo, OutputTarget& target, Diagnostics& diag,
                  const std::function<void(const FrameSlot&)>& on_written);

}  // namespace fcd
