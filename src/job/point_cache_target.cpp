// A point cache (PC2, MDD), which the chunks of one job fill together. Every run, chunked or
// not, writes its frames at their offsets in the hidden ".<name>.partial" beside the final
// name. Under the folder lock a batch of frames is first claimed in the journal (frame, offset,
// size, checksum) and then written; the run that finds every frame claimed reads the file
// back, checks each frame against its claim, records the whole file's checksum and renames it
// into place. So the final name only ever holds a whole, verified sequence, N chunks give the
// bytes of one run, and a claim left by a kill is checked before it is believed.
//
// A run that writes every frame of the job itself, in order, sums the file as it writes it and
// needs no reading back: each frame of the job has one set of bytes, so whatever another chunk
// claimed or half-wrote there meanwhile is what this run wrote. The data is fsynced only with
// --durable (docs/robustness.md: a kill never needs it; after a power loss the checksums send
// the frames that did not reach the disk back to be written).
#include <sys/stat.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string_view>

#include "core/cancel.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/memory_pages.h"
#include "fsys/dir.h"
#include "fsys/folder_lock.h"
#include "fsys/shared_file.h"
#include "fsys/stale_temporaries.h"
#include "job/deform_job.h"
#include "job/plan.h"
#include "job/targets.h"
#include "job/verify.h"
#include "record/journal.h"

namespace fcd {

namespace {

// The bytes of a frame written (and summed) at a time: dd's block size.
constexpr std::size_t kWritePiece = std::size_t{4} << 20;

class PointCacheTarget final : public OutputTarget {
 public:
  PointCacheTarget(const JobPlan& plan, const DeformOptions& o, const Dir& dir, Diagnostics& diag)
      : plan_(plan),
        o_(o),
        dir_(dir),
        diag_(diag),
        encoder_(plan.out->fixed_frame_encoder(plan.rest, plan.options)),
        journal_(dir, plan.manifest_name, plan.identity),
        info_(plan.range.start, plan.range.end, plan.range.step, plan.anim.fps),
        final_(plan.names.front()),
        partial_("." + final_ + ".partial") {
    header_ = encoder_->header(info_);
    frame_bytes_ = encoder_->frameBytes();
  }

  std::vector<bool> open() override {
    FolderLock lock(dir_);
    removeStaleTemporaries(dir_);
    bool fresh = false;
    Manifest state = journal_.open(o_.overwrite, fresh);
    const Decision d = decide(state, fresh);
    std::vector<JournalRecord> records;
    if (fresh) {
      journal_.recordJob();
      recorded_ = true;
      dir_.remove(partial_);  // no record vouches for a frame of it
    }
    if (d.whole) return std::vector<bool>(plan_.frames.size(), true);
    if (dir_.stat(final_)) {
      // Damaged, another job's, or to be rewritten: it goes back to being filled, and its
      // frames are checked one by one (decide() did).
      if (!dir_.stat(partial_))
        dir_.rename(final_, partial_);
      else
        dir_.remove(final_);
    }
    if (state.complete) {
      records.push_back(JournalRecord::incomplete());
      state.complete.reset();
    }
    bool created = false;
    file_ = std::make_unique<SharedFile>(dir_, partial_, fileBytes(), created);
    created_ = created;
    if (created)  // claims about an earlier file's bytes
      for (const ManifestEntry& e : state.frames) records.push_back(JournalRecord::drop(e.frame));
    file_->writeAt(0, header_);  // the same bytes from every run of the job
    std::vector<bool> done(plan_.frames.size(), false);
    for (std::size_t i = 0; i < plan_.frames.size() && !created; ++i) {
      if (!d.recorded[i]) continue;
      done[i] = d.out.fill[i].action == OutputAction::Skip;
      if (!done[i]) records.push_back(JournalRecord::drop(plan_.frames[i]));
    }
    journal_.append(records);
    // Summed as written when this run writes the whole job (no chunk, nothing skipped).
    const bool all = plan_.frames == plan_.all_frames &&
                     std::none_of(done.begin(), done.end(), [](bool b) { return b; });
    if (all) {
      written_.emplace();
      written_->whole.update(header_);
    }
    return done;
  }

  std::vector<PlannedOutput> survey() override {
    FolderLock lock(dir_);
    bool fresh = false;
    const Manifest state = journal_.open(o_.overwrite, fresh);
    return {decide(state, fresh).out};
  }

  void encode(FrameSlot& s) override {
    holdFrameBytes(s);
    encoder_->encode(frameView(s, plan_.anim.fps), s.bytes);
    s.size = s.bytes.size();
    s.checksum = checksumHex(s.bytes);
  }

  bool encodesRuns() const override { return encoder_->runBytesPerPoint() > 0; }

  void beginRuns(FrameSlot& s) override {
    holdFrameBytes(s);
    s.bytes.resize(frame_bytes_);  // zeroed once per slot; later frames find it sized
    s.sum = std::make_unique<Checksum>();
  }

  void encodeRun(FrameSlot& s, std::size_t first, std::span<const Vec3> positions) override {
    const std::size_t per_point = encoder_->runBytesPerPoint();
    char* at = s.bytes.data() + first * per_point;
    encoder_->encodeRun(positions, at);
    s.sum->update(std::string_view(at, positions.size() * per_point));
  }

  void endRuns(FrameSlot& s) override {
    s.size = s.bytes.size();
    s.checksum = s.sum->hex();
    s.sum.reset();
  }

  void publish(const std::vector<FrameSlot*>& slots) override {
    FolderLock lock(dir_);
    if (!file_->isCurrent())
      fail(ErrorKind::IoError, dir_.pathOf(partial_),
           "another run replaced the file being filled while this one wrote (run again with "
           "--resume)");
    std::vector<JournalRecord> records;
    for (const FrameSlot* s : slots)
      records.push_back(
          JournalRecord::frame({s->frame, final_, s->size, s->checksum, offsetOf(s->frame)}));
    journal_.append(records);  // claimed first: a kill between the two is caught by --resume
    for (const FrameSlot* s : slots) {
      // The frame loop hands the frames on in order; any other order reads the file back.
      if (written_ && !(written_->checksums.size() < plan_.all_frames.size() &&
                        plan_.all_frames[written_->checksums.size()] == s->frame))
        written_.reset();
      // Written and summed a piece at a time: the sum reads each piece while the copy into
      // the page cache has it in the cache, and one write of a whole large frame (118 MB at
      // 10M vertices) was several times slower than the same bytes in pieces.
      const std::string_view bytes = s->bytes;
      const std::uint64_t at = offsetOf(s->frame);
      for (std::size_t done = 0; done < bytes.size(); done += kWritePiece) {
        const std::string_view piece = bytes.substr(done, kWritePiece);
        file_->writeAt(at + done, piece);
        if (written_) written_->whole.update(piece);
      }
      if (written_) written_->checksums.push_back(s->checksum);
    }
  }

  std::vector<std::string> finish() override {
    FolderLock lock(dir_);
    std::vector<std::string> files;
    if (file_ && file_->isCurrent() && completeIfWhole()) files.push_back(dir_.pathOf(final_));
    journal_.compact();
    return files;
  }

  void abandon() noexcept override {
    try {
      FolderLock lock(dir_);
      // A file this run made and nobody claimed a frame of holds nothing worth keeping.
      if (created_ && file_ && file_->isCurrent() && journal_.load().frames.empty())
        dir_.remove(partial_);
    } catch (...) {
    }
    compactQuietly(dir_, &journal_, recorded_);
  }

 private:
  // Room for a frame's bytes in |s|, on 2 MB pages: pwrite copies from them, and a 118 MB
  // frame (10M vertices) on 4 KB pages copied at a fraction of the speed on this kind of
  // virtual machine.
  void holdFrameBytes(FrameSlot& s) const {
    if (s.bytes.capacity() >= frame_bytes_) return;
    s.bytes = std::string();
    s.bytes.reserve(frame_bytes_);
    adviseHugePages(s.bytes.data(), frame_bytes_);
  }

  std::uint64_t fileBytes() const {
    return header_.size() + static_cast<std::uint64_t>(info_.frameCount()) * frame_bytes_;
  }
  std::uint64_t offsetOf(double frame) const {
    return header_.size() + static_cast<std::uint64_t>(info_.indexOf(frame)) * frame_bytes_;
  }

  // Whether |e| claims the bytes at its frame's place in the file |name| holds.
  bool frameMatches(const std::string& name, const ManifestEntry& e) const {
    if (!e.offset || *e.offset != offsetOf(e.frame) || e.bytes != frame_bytes_) return false;
    return bytesMatch(dir_, name, *e.offset, frame_bytes_, e.checksum);
  }

  struct Decision {
    bool whole = false;  // --resume and the file is complete: nothing to write
    PlannedOutput out;
    std::vector<bool> recorded;  // per frame of the run: claimed in this job's file
  };

  // Under the folder lock, from the journal's |state| (|fresh|: no record of this job, which
  // open() then makes, removing the partial file): the file and each of this run's frames as
  // they are, and what the run does with them. The frames are checked in the file open() will
  // fill: the partial one, else the final one that goes back to being filled. Throws for an
  // output in the way (neither --overwrite nor --resume).
  Decision decide(const Manifest& state, bool fresh) const {
    if (!o_.resume && !o_.overwrite) {
      if (dir_.stat(final_))
        fail(ErrorKind::CannotCreate, dir_.pathOf(final_),
             "output exists (use --overwrite or --resume)");
      for (double f : plan_.frames)
        if (const ManifestEntry* e = state.find(f); e && e->file == final_)
          fail(ErrorKind::CannotCreate, dir_.pathOf(final_),
               "frame " + frameText(f) +
                   " is in the file already (use --resume to write only what is missing, or "
                   "--overwrite)");
    }
    Decision d;
    d.out.file = dir_.pathOf(final_);
    d.out.frames = plan_.frames;
    d.recorded.assign(plan_.frames.size(), false);
    const auto final_st = dir_.stat(final_);
    if (final_st && o_.resume && state.complete && state.complete->file == final_ &&
        fileMatches(dir_, *state.complete, o_.cancel)) {
      d.whole = true;
      d.out.action = OutputAction::Skip;
      d.out.reason = "whole: size and checksum match the manifest";
      for (double f : plan_.frames) d.out.fill.push_back({f, OutputAction::Skip});
      return d;
    }
    // The file the frames are filled in (a symlink is removed and a new file made instead).
    const auto partial_st = fresh ? std::nullopt : dir_.stat(partial_);
    const bool regular_partial = partial_st && S_ISREG(partial_st->st_mode);
    const bool regular_final = final_st && S_ISREG(final_st->st_mode);
    const std::string source = partial_st      ? (regular_partial ? partial_ : "")
                               : regular_final ? final_
                                               : "";
    if (final_st) {
      d.out.action = o_.resume ? OutputAction::Damaged : OutputAction::Replace;
      d.out.reason = o_.resume ? "not vouched for whole by the manifest: its frames are checked "
                                 "one by one, and those that do not match are written again"
                               : "exists; --overwrite writes it again";
    } else if (state.complete && state.complete->file == final_) {
      d.out.action = OutputAction::Missing;
      d.out.reason = "the manifest records it whole, but the file is gone";
    } else {
      d.out.reason = source == partial_ ? "not whole yet: frames are filled in " + partial_
                                        : "not in the folder";
    }
    for (std::size_t i = 0; i < plan_.frames.size(); ++i) {
      const double f = plan_.frames[i];
      const ManifestEntry* e = state.find(f);
      d.recorded[i] = e && e->file == final_;
      OutputAction a = OutputAction::New;
      if (d.recorded[i])
        a = source.empty()             ? OutputAction::Missing
            : !o_.resume               ? OutputAction::Replace
            : frameMatches(source, *e) ? OutputAction::Skip
                                       : OutputAction::Damaged;
      d.out.fill.push_back({f, a});
    }
    return d;
  }

  // When every frame of the job is claimed: checks each against its claim while summing the
  // whole file, then records the sum and renames the file into place. Claims that fail (a
  // chunk killed between claim and write) are dropped, for --resume to write.
  bool completeIfWhole() {
    const Manifest state = journal_.load();
    for (double f : plan_.all_frames) {
      const ManifestEntry* e = state.find(f);
      if (!e || e->file != final_) return false;
    }
    if (written_ && written_->checksums.size() == plan_.all_frames.size()) {
      bool claimed = true;  // every claim is of the bytes this run wrote
      for (std::size_t i = 0; i < plan_.all_frames.size() && claimed; ++i)
        claimed = state.find(plan_.all_frames[i])->checksum == written_->checksums[i];
      if (claimed) return publishWhole(written_->whole.hex());
    }
    Checksum whole;
    const std::string head = file_->readAt(0, header_.size());
    whole.update(head);
    bool ok = head == header_;
    std::vector<JournalRecord> drops;
    for (double f : plan_.all_frames) {
      throwIfCancelled(o_.cancel);
      const std::string bytes = file_->readAt(offsetOf(f), frame_bytes_);
      whole.update(bytes);
      if (checksumHex(bytes) != state.find(f)->checksum) drops.push_back(JournalRecord::drop(f));
    }
    if (!ok) file_->writeAt(0, header_);  // every run writes it; only damage changes it
    if (!drops.empty()) {
      journal_.append(drops);
      diag_.warn(dir_.pathOf(partial_) + ": " + std::to_string(drops.size()) +
                 " frame(s) claimed by a run that was stopped are not in the file; run again "
                 "with --resume to write them");
      return false;
    }
    if (!ok) return completeIfWhole();
    return publishWhole(whole.hex());
  }

  // Records the whole file's |checksum| and renames it into place; with --durable its bytes
  // reach the disk first and the rename after, so that a power loss keeps a finished job.
  bool publishWhole(const std::string& checksum) {
    if (o_.durable) file_->sync();
    journal_.append({JournalRecord::completed({0, final_, fileBytes(), checksum, {}})});
    dir_.rename(partial_, final_);
    if (o_.durable) dir_.sync();
    return true;
  }

  const JobPlan& plan_;
  const DeformOptions& o_;
  const Dir& dir_;
  Diagnostics& diag_;
  std::unique_ptr<FixedFrameEncoder> encoder_;
  Journal journal_;
  SequenceInfo info_;
  std::string final_, partial_, header_;
  std::size_t frame_bytes_ = 0;
  std::unique_ptr<SharedFile> file_;
  bool created_ = false, recorded_ = false;
  // What this run wrote, while it is the whole job from the header on, in order.
  struct Written {
    Checksum whole;
    std::vector<std::string> checksums;  // of the frames of plan_.all_frames written so far
  };
  std::optional<Written> written_;
};

}  // namespace

std::unique_ptr<OutputTarget> makePointCacheTarget(const JobPlan& plan, const DeformOptions& o,
                                                   const Dir& dir, Diagnostics& diag) {
  return std::make_unique<PointCacheTarget>(plan, o, dir, diag);
}

}  // namespace fcd
