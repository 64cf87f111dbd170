// One point cache filled by the chunks of a job (SequenceInfo::shared_file): every chunk,
// and a whole run alike, writes its frames at their offsets in a hidden shared file
// ".<name>.partial" beside the final name, records them in the manifest under the folder
// lock, and the chunk that completes the set renames the file into place. So the final name
// only ever holds a whole sequence, and N chunks give the bytes of one run.
#pragma once

#include <string>
#include <vector>

#include "job/manifest.h"

namespace fcd {

class SharedSequence {
 public:
  SharedSequence(std::string manifest_path, std::string final_path, Manifest job,
                 std::vector<int> all_frames);

  const std::string& partialPath() const { return partial_; }

  // Under the folder lock: keeps the shared file when it belongs to this job (unless
  // |restart|), else starts it anew and drops the manifest's entries for it; then calls
  // |open_writer| (still under the lock, so that one chunk sizes the file and writes its
  // header). Returns which of |frames| the file holds already.
  template <typename OpenWriter>
  std::vector<bool> open(const std::vector<int>& frames, bool restart, OpenWriter open_writer);

  // Under the folder lock: records |written| and, when every frame is in, renames the shared
  // file over the final name. Returns whether it did.
  bool close(const std::vector<ManifestEntry>& written);

 private:
  std::vector<bool> prepare(const std::vector<int>& frames, bool restart);

  std::string manifest_, final_, partial_, dir_;
  Manifest job_;
  std::vector<int> all_frames_;
};

template <typename OpenWriter>
std::vector<bool> SharedSequence::open(const std::vector<int>& frames, bool restart,
                                       OpenWriter open_writer) {
  FolderLock lock(dir_);
  std::vector<bool> done = prepare(frames, restart);
  open_writer();
  return done;
}

}  // namespace fcd
