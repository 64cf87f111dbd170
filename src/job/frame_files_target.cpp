// A file per frame: each is written under a temporary name by a worker, then, under the folder
// lock, claimed in the journal and renamed into place. A claim made just before a kill whose
// rename never happened is caught by --resume, which checks every claim against the file.
#include <memory>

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
    std::vector<bool> done(plan_.frames.size(), false);
    std::vector<std::pair<std::size_t, ManifestEntry>> claimed;  // to check, outside the lock
    {
      FolderLock lock(dir_);
      removeStaleTemporaries(dir_);
      bool fresh = false;
      const Manifest state = journal_ ? journal_->open(o_.overwrite, fresh) : Manifest{};
      for (std::size_t i = 0; i < plan_.frames.size(); ++i) {
        const std::string& name = plan_.names[i];
        const bool exists = dir_.stat(name).has_value();
        const ManifestEntry* e = state.find(plan_.frames[i]);
        if (o_.resume && exists && e && e->file == name)
          claimed.emplace_back(i, *e);
        else if (exists && !o_.overwrite && !o_.resume)
          fail(ErrorKind::CannotCreate, dir_.pathOf(name),
               "output exists (use --overwrite or --resume)");
      }
      if (fresh) journal_->recordJob();
      recorded_ = fresh;
    }
    // A frame of the same job has the same bytes whoever writes it, so no lock is needed here.
    for (const auto& [i, e] : claimed) done[i] = fileMatches(dir_, e, o_.cancel);
    return done;
  }

  void encode(FrameSlot& s) override {
    s.file = std::make_unique<AtomicFile>(dir_, plan_.names[s.index]);
    Checksum sum;
    // Streamed to the file and its checksum in pieces that are still in the cache.
    ByteSink sink([&](std::string_view piece) {
      throwIfCancelled(o_.cancel);
      s.file->write(piece);
      sum.update(piece);
    });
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
    dir_.syncAll();
    return {};
  }

  void abandon() noexcept override { compactQuietly(dir_, journal_.get(), recorded_); }

 private:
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
