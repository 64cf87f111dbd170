// The output targets (output_target.h) and what they share.
#pragma once

#include <memory>

#include "job/output_target.h"

namespace fcd {

class Journal;

std::unique_ptr<OutputTarget> makeFrameFilesTarget(const JobPlan& plan, const DeformOptions& o,
                                                   const Dir& dir);
std::unique_ptr<OutputTarget> makeStdoutTarget(const JobPlan& plan, const DeformOptions& o);
std::unique_ptr<OutputTarget> makePointCacheTarget(const JobPlan& plan, const DeformOptions& o,
                                                   const Dir& dir, Diagnostics& diag);
std::unique_ptr<OutputTarget> makeWholeFileTarget(const JobPlan& plan, const DeformOptions& o,
                                                  const Dir& dir);

// Folds |journal| (may be null) into its manifest under the folder lock, on the way out of a
// failed run (a record this run made that holds no frame is removed); a failure (a full disk)
// leaves the journal, which says the same.
void compactQuietly(const Dir& dir, Journal* journal, bool recorded_here) noexcept;

}  // namespace fcd
