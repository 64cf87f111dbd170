#include "job/shared_sequence.h"

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"

namespace fcd {

namespace fs = std::filesystem;

SharedSequence::SharedSequence(std::string manifest_path, std::string final_path, Manifest job,
                               std::vector<int> all_frames)
    : manifest_(std::move(manifest_path)),
      final_(std::move(final_path)),
      job_(std::move(job)),
      all_frames_(std::move(all_frames)) {
  const fs::path p(final_);
  dir_ = p.parent_path().empty() ? "." : p.parent_path().string();
  partial_ = (p.parent_path() / ("." + p.filename().string() + ".partial")).string();
}

std::vector<bool> SharedSequence::prepare(const std::vector<int>& frames, bool restart) {
  const std::string name = fs::path(final_).filename().string();
  std::optional<Manifest> m = readManifestOrNone(manifest_);
  std::error_code ec;
  const bool ours = m && m->sameJob(job_) && fs::exists(partial_, ec) && !restart;
  std::vector<bool> done(frames.size(), false);
  if (ours) {
    for (size_t i = 0; i < frames.size(); ++i) {
      const ManifestEntry* e = m->find(frames[i]);
      done[i] = e && e->file == name;
    }
    return done;
  }
  // Start anew: no entry may vouch for frames of an older shared file.
  fs::remove(partial_, ec);
  Manifest fresh = job_;
  fresh.frames.clear();
  if (m && m->sameJob(job_))
    for (const ManifestEntry& e : m->frames)
      if (e.file != name) fresh.frames.push_back(e);
  writeFileAtomic(manifest_, manifestToJson(fresh));
  return done;
}

bool SharedSequence::close(const std::vector<ManifestEntry>& written) {
  FolderLock lock(dir_);
  Manifest run = job_;
  run.frames = written;
  const Manifest merged = mergedManifest(readManifestOrNone(manifest_), run);
  const std::string name = fs::path(final_).filename().string();
  bool complete = true;
  for (int f : all_frames_) {
    const ManifestEntry* e = merged.find(f);
    complete = complete && e && e->file == name;
  }
  if (complete && std::rename(partial_.c_str(), final_.c_str()) != 0)
    fail(ErrorKind::IoError, final_, "cannot rename the completed sequence into place");
  writeFileAtomic(manifest_, manifestToJson(merged));
  return complete;
}

}  // namespace fcd
