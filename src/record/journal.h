// The journal of an output: what the runs of one job have finished, recorded as it happens so
// that a run killed at any instant loses nothing it finished (docs/robustness.md has the model).
//
// The manifest (manifest.h) is the journal's snapshot. Beside it, ".<stem>.<format>.journal"
// holds lines appended since: a header naming the manifest's bytes it continues (their XXH64)
// and a random epoch, then one record per line, each line ending in the XXH64 of its text, so
// a torn last line is seen and cut off. Compaction writes the snapshot (durably, by rename)
// and then removes the journal; a journal whose base is not the manifest's bytes is left over
// from before a compaction and is ignored. Every call is made under the folder lock.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "record/manifest.h"

namespace fcd {

class Dir;

struct JournalRecord {
  enum class Kind { Frame, Drop, Complete, Incomplete };
  Kind kind = Kind::Frame;
  ManifestEntry entry;  // Frame, Complete; Drop uses entry.frame

  static JournalRecord frame(ManifestEntry e) { return {Kind::Frame, std::move(e)}; }
  static JournalRecord drop(double frame) { return {Kind::Drop, {frame, "", 0, "", {}}}; }
  static JournalRecord completed(ManifestEntry e) { return {Kind::Complete, std::move(e)}; }
  static JournalRecord incomplete() { return {Kind::Incomplete, {}}; }
};

class Journal {
 public:
  // The journal of the job |identity| (its frames are ignored) whose manifest is
  // |manifest_name| in |dir|; the journal beside it is journalNameFor(manifest_name).
  Journal(const Dir& dir, std::string manifest_name, Manifest identity);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // The manifest with the journal's records applied; a Manifest with an empty tool_version
  // when there is none. Throws fcd::Error (DataInvalid) for a damaged manifest.
  Manifest load() const;

  // The state this run starts from. Refuses a folder holding another job's output
  // (CannotCreate, naming what differs) or a damaged manifest, unless |replace|. Sets |fresh|
  // when the folder holds no record of this job (none, or one to be replaced): the caller
  // then calls recordJob() once its own checks have passed, before its first frame.
  Manifest open(bool replace, bool& fresh);
  // Records this job with no frames, replacing whatever record was there.
  void recordJob();

  // Appends |records| (one write; they outlive a kill of the process). Throws fcd::Error
  // (CannotCreate) when another job took the folder over (--overwrite) since this run started.
  void append(const std::vector<JournalRecord>& records);

  // Folds the journal into the manifest and removes it.
  void compact();
  // compact(), but a record of this job that holds no frame is removed instead (a run that
  // recorded the job and failed before its first frame leaves nothing behind).
  void compactOrForget();

 private:
  void ensureCurrent();
  void createJournal(const std::string& base);

  const Dir& dir_;
  std::string manifest_, journal_;
  Manifest identity_;
  int fd_ = -1;
  ino_t ino_ = 0;
  std::string header_;  // our journal's first line, as written
};

// What an output's manifest and journal vouch for, read without a lock (compare, tests).
// Throws fcd::Error (InputMissing) when there is no manifest, DataInvalid when it is damaged.
Manifest readJobRecord(const std::string& manifest_path);

// The journal's name for a manifest's: ".<stem>.<format>.journal".
std::string journalNameFor(const std::string& manifest_name);

}  // namespace fcd
