#include "job/output_target.h"

#include "fsys/folder_lock.h"
#include "job/plan.h"
#include "job/targets.h"
#include "record/journal.h"

namespace fcd {

std::unique_ptr<OutputTarget> makeOutputTarget(const JobPlan& plan, const DeformOptions& o,
                                               const Dir* dir, Diagnostics& diag) {
  if (!dir) return makeStdoutTarget(plan, o);
  if (plan.out->isChunkable()) return makePointCacheTarget(plan, o, *dir, diag);
  if (plan.sequence) return makeWholeFileTarget(plan, o, *dir);
  return makeFrameFilesTarget(plan, o, *dir);
}

const char* actionName(OutputAction a) {
  switch (a) {
    case OutputAction::New:
      return "new";
    case OutputAction::Replace:
      return "replace";
    case OutputAction::Damaged:
      return "damaged";
    case OutputAction::Missing:
      return "missing";
    case OutputAction::Skip:
      break;
  }
  return "skip";
}

FrameView frameView(const FrameSlot& s, double fps) {
  return {s.frame, s.frame / fps, s.positions, s.normals};
}

void compactQuietly(const Dir& dir, Journal* journal, bool recorded_here) noexcept {
  if (!journal) return;
  try {
    FolderLock lock(dir);
    if (recorded_here)
      journal->compactOrForget();
    else
      journal->compact();
  } catch (...) {
  }
}

}  // namespace fcd
