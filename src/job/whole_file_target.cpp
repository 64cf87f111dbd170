// A sequence file written once every frame is in (glb): the writer keeps the frames, and
// finish() streams the file through a temporary, checking for signals as it goes, then claims
// it in the journal and renames it into place. It is all or nothing: --resume keeps it only
// when it matches its recorded checksum.
#include <memory>

#include "core/cancel.h"
#include "core/checksum.h"
#include "core/error.h"
#include "fsys/dir.h"
#include "fsys/folder_lock.h"
#include "fsys/stale_temporaries.h"
#include "job/deform_job.h"
#include "job/plan.h"
#include "job/targets.h"
#include "job/verify.h"
#include "record/journal.h"

namespace fcd {

namespace {

class WholeFileTarget final : public OutputTarget {
 public:
  WholeFileTarget(const JobPlan& plan, const DeformOptions& o, const Dir& dir)
      : plan_(plan),
        o_(o),
        dir_(dir),
        writer_(plan.out->sequence_writer(plan.rest, plan.options)),
        name_(plan.names.front()) {
    if (!plan.manifest_name.empty())
      journal_ = std::make_unique<Journal>(dir, plan.manifest_name, plan.identity);
  }

  std::vector<bool> open() override {
    writer_->begin(
        SequenceInfo(plan_.range.start, plan_.range.end, plan_.range.step, plan_.anim.fps),
        dir_.pathOf(name_));
    FolderLock lock(dir_);
    removeStaleTemporaries(dir_);
    bool fresh = false;
    const PlannedOutput d = decide(journal_ ? journal_->open(o_.overwrite, fresh) : Manifest{});
    if (fresh) journal_->recordJob();
    recorded_ = fresh;
    return std::vector<bool>(plan_.frames.size(), d.action == OutputAction::Skip);
  }

  std::vector<PlannedOutput> survey() override {
    FolderLock lock(dir_);
    bool fresh = false;
    return {decide(journal_ ? journal_->open(o_.overwrite, fresh) : Manifest{})};
  }

  void encode(FrameSlot&) override {}  // the frames are kept by publish()

  void publish(const std::vector<FrameSlot*>& slots) override {
    for (const FrameSlot* s : slots) writer_->writeFrame(frameView(*s, plan_.anim.fps));
    frames_ += slots.size();
  }

  std::vector<std::string> finish() override {
    if (frames_ == 0) {  // complete already
      compactQuietly(dir_, journal_.get(), recorded_);
      return {};
    }
    AtomicFile file(dir_, name_);
    Checksum sum;
    ByteSink sink([&](std::string_view piece) {
      throwIfCancelled(o_.cancel);
      file.write(piece);
      sum.update(piece);
    });
    writer_->finish(sink);
    file.close(o_.durable);
    FolderLock lock(dir_);
    if (journal_)
      journal_->append({JournalRecord::completed({0, name_, sink.size(), sum.hex(), {}})});
    file.publish();
    if (o_.durable) dir_.sync();
    if (journal_) journal_->compact();
    return {dir_.pathOf(name_)};
  }

  void abandon() noexcept override { compactQuietly(dir_, journal_.get(), recorded_); }

 private:
  // Under the folder lock, from the journal's |state|: the file as it is and what the run does
  // with it. Throws for an output in the way (neither --overwrite nor --resume).
  PlannedOutput decide(const Manifest& state) const {
    PlannedOutput d;
    d.file = dir_.pathOf(name_);
    d.frames = plan_.frames;
    const bool recorded = state.complete && state.complete->file == name_;
    if (dir_.stat(name_)) {
      if (o_.resume && recorded && fileMatches(dir_, *state.complete, o_.cancel)) {
        d.action = OutputAction::Skip;
        d.reason = "whole: size and checksum match the manifest";
      } else if (!o_.resume && !o_.overwrite) {
        fail(ErrorKind::CannotCreate, dir_.pathOf(name_),
             "output exists (use --overwrite or --resume)");
      } else if (o_.resume && recorded) {
        d.action = OutputAction::Damaged;
        d.reason = "its bytes do not match the manifest's record";
      } else {
        d.action = OutputAction::Replace;
        d.reason = o_.overwrite ? "exists; --overwrite replaces it"
                                : "exists, but no record of the manifest vouches for it";
      }
    } else if (recorded) {
      d.action = OutputAction::Missing;
      d.reason = "the manifest records it, but the file is gone";
    } else {
      d.reason = "not in the folder";
    }
    return d;
  }

  const JobPlan& plan_;
  const DeformOptions& o_;
  const Dir& dir_;
  std::unique_ptr<SequenceWriter> writer_;
  std::unique_ptr<Journal> journal_;
  bool recorded_ = false;  // this run recorded the job
  std::string name_;
  std::size_t frames_ = 0;
};

}  // namespace

std::unique_ptr<OutputTarget> makeWholeFileTarget(const JobPlan& plan, const DeformOptions& o,
                                                  const Dir& dir) {
  return std::make_unique<WholeFileTarget>(plan, o, dir);
}

}  // namespace fcd
