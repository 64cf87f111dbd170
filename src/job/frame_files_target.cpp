// A file per frame: each is written under a temporary name by a worker, then, under the folder
// lock, claimed in the journal and renamed into place. A claim made just before a kill whose
// rename never happened is caught by --resume, which checks every claim against the file.
#include <memory>
#include <optional>

#include "core/cancel.h"
#include "core/checksum.h"
#include "core/error.h"
#include "fsys/dir.h"
#include "fsys/folder_lock.h"
#include "fsys/stale_temporaries.h"
#include "job/deform_job.h"
#include "job/output_target.h"
#include "job/plan.h"
#include "job/targets.h"
#include "job/verify.h"
#include "record/journal.h"

namespace fcd {

namespace {

class FrameFilesTarget final : public OutputTarget {
 public:
  FrameFilesTarget(const JobPlan& plan, const DeformOptions& o, const Dir& dir)
      : plan_(plan), o_(o), dir_(dir), encoder_(plan.out->frame_encoder(plan.rest, plan.options)) {
    if (!plan.manifest_name.empty())
      journal_ = std::make_unique<Journal>(dir, plan.manifest_name, plan.identity);
  }

  std::vector<bool> open() override {
    std::vector<Decision> decisions;
    {
      FolderLock lock(dir_);
      removeStaleTemporaries(dir_);
      bool fresh = false;
      decisions = decide(journal_ ? journal_->open(o_.overwrite, fresh) : Manifest{});
      if (fresh) journal_->recordJob();
      recorded_ = fresh;
    }
    verify(decisions);
    std::vector<bool> done(plan_.frames.size(), false);
    for (std::size_t i = 0; i < decisions.size(); ++i)
      done[i] = decisions[i].out.action == OutputAction::Skip;
    return done;
  }

  std::vector<PlannedOutput> survey() override {
    std::vector<Decision> decisions;
    {
      FolderLock lock(dir_);
      bool fresh = false;
      decisions = decide(journal_ ? journal_->open(o_.overwrite, fresh) : Manifest{});
    }
    verify(decisions);
    std::vector<PlannedOutput> out;
    for (Decision& d : decisions) out.push_back(std::move(d.out));
    return out;
  }

  void encode(FrameSlot& s) override {
    s.file = std::make_unique<AtomicFile>(dir_, plan_.names[s.index]);
    Checksum sum;
    // Streamed to the file and its checksum in pieces that are still in the cache.
    // On a core that would idle otherwise, the writing and summing run beside the encoding.
    ByteSink sink(
        [&](std::string_view piece) {
          throwIfCancelled(o_.cancel);
          s.file->write(piece);
          sum.update(piece);
        },
        ByteSink::kChunk, s.spare_core ? ByteSink::DrainOn::kHelper : ByteSink::DrainOn::kCaller);
    encoder_->encode(frameView(s, plan_.anim.fps), sink);
    sink.flush();
    s.file->close();
    s.size = sink.size();
    s.checksum = sum.hex();
  }

  void publish(const std::vector<FrameSlot*>& slots) override {
    FolderLock lock(dir_);
    if (journal_) {
      std::vector<JournalRecord> records;
      for (const FrameSlot* s : slots)
        records.push_back(
            JournalRecord::frame({s->frame, plan_.names[s->index], s->size, s->checksum, {}}));
      journal_->append(records);
    }
    for (FrameSlot* s : slots) {
      s->file->publish();
      s->file.reset();
    }
  }

  std::vector<std::string> finish() override {
    if (journal_) {
      FolderLock lock(dir_);
      journal_->compact();
    }
    // As for point caches (docs/robustness.md): a kill loses nothing written; after a power
    // loss --resume checks every frame against its record. --durable waits for the disk.
    if (o_.durable) dir_.syncAll();
    return {};
  }

  void abandon() noexcept override { compactQuietly(dir_, journal_.get(), recorded_); }

 private:
  // What becomes of one frame's file; |claim| is the record --resume checks against it.
  struct Decision {
    PlannedOutput out;
    std::optional<ManifestEntry> claim;
  };

  // Under the folder lock, from the journal's |state|: each frame's file as it is, and what
  // the run does with it. Throws for an output in the way (neither --overwrite nor --resume).
  std::vector<Decision> decide(const Manifest& state) const {
    std::vector<Decision> decisions(plan_.frames.size());
    for (std::size_t i = 0; i < plan_.frames.size(); ++i) {
      const std::string& name = plan_.names[i];
      Decision& d = decisions[i];
      d.out.file = dir_.pathOf(name);
      d.out.frames = {plan_.frames[i]};
      const bool exists = dir_.stat(name).has_value();
      const ManifestEntry* e = state.find(plan_.frames[i]);
      const bool recorded = e && e->file == name;
      if (o_.resume && exists && recorded) {
        d.claim = *e;  // verify() decides between Skip and Damaged
      } else if (exists && !o_.overwrite && !o_.resume) {
        fail(ErrorKind::CannotCreate, dir_.pathOf(name),
             "output exists (use --overwrite or --resume)");
      } else if (exists) {
        d.out.action = OutputAction::Replace;
        d.out.reason = o_.overwrite ? "exists; --overwrite replaces it"
                                    : "exists, but no record of the manifest vouches for it";
      } else if (recorded) {
        d.out.action = OutputAction::Missing;
        d.out.reason = "the manifest records it, but the file is gone";
      } else {
        d.out.reason = "not in the folder";
      }
    }
    return decisions;
  }

  // Checks each claim against its file; a frame of the same job has the same bytes whoever
  // writes it, so no lock is needed here.
  void verify(std::vector<Decision>& decisions) const {
    for (Decision& d : decisions) {
      if (!d.claim) continue;
      const bool whole = fileMatches(dir_, *d.claim, o_.cancel);
      d.out.action = whole ? OutputAction::Skip : OutputAction::Damaged;
      d.out.reason = whole ? "whole: size and checksum match the manifest"
                           : "its bytes do not match the manifest's record";
    }
  }

  const JobPlan& plan_;
  const DeformOptions& o_;
  const Dir& dir_;
  std::unique_ptr<FrameEncoder> encoder_;
  std::unique_ptr<Journal> journal_;
  bool recorded_ = false;  // this run recorded the job
};

}  // namespace

std::unique_ptr<OutputTarget> makeFrameFilesTarget(const JobPlan& plan, const DeformOptions& o,
                                                   const Dir& dir) {
  return std::make_unique<FrameFilesTarget>(plan, o, dir);
}

}  // namespace fcd
