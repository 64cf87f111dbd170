#include "record/journal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/checksum.h"
#include "core/error.h"
#include "fsys/dir.h"
#include "fsys/folder_lock.h"
#include "support/golden.h"

namespace fcd {
namespace {

namespace fs = std::filesystem;
using test::readText;
using test::ScratchDir;

Manifest job(const std::string& anim_checksum = "00000000000000aa") {
  Manifest m;
  m.tool_version = "9.9";
  m.mesh_name = "spot.obj";
  m.mesh_checksum = "00000000000000bb";
  m.animation_name = "tt.json";
  m.animation_checksum = anim_checksum;
  m.options = {{"format", "obj"}};
  return m;
}

ManifestEntry entry(int frame) {
  return {static_cast<double>(frame),
          "spot." + std::to_string(frame) + ".obj",
          100u + static_cast<unsigned>(frame),
          checksumHex(std::to_string(frame)),
          {}};
}

struct Folder {
  ScratchDir scratch{"journal"};
  Dir dir{scratch.str()};
  std::string manifest = "spot.obj.manifest.json", journal = ".spot.obj.journal";
  Journal make(const Manifest& m = job()) { return Journal(dir, manifest, m); }
};

std::vector<double> framesOf(const Manifest& m) {
  std::vector<double> out;
  for (const ManifestEntry& e : m.frames) out.push_back(e.frame);
  return out;
}

// Issue 11 (1): the manifest was written only at the end of a run, so a SIGKILL lost every
// frame. Each append is on disk before append() returns, in a journal that outlives the run.
TEST(Journal, WhatIsAppendedIsThereForTheNextRunWithoutACompaction) {
  Folder f;
  {
    Journal j = f.make();
    bool fresh = false;
    j.open(false, fresh);
    EXPECT_TRUE(fresh);
    j.recordJob();
    EXPECT_TRUE(fs::exists(f.scratch / f.manifest)) << "the job is recorded before any frame";
    j.append({JournalRecord::frame(entry(1)), JournalRecord::frame(entry(2))});
    j.append({JournalRecord::frame(entry(3))});
  }  // killed here: never compacted
  Journal next = f.make();
  bool fresh = true;
  const Manifest m = next.open(false, fresh);
  EXPECT_FALSE(fresh);
  EXPECT_EQ(framesOf(m), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(m.find(2)->checksum, entry(2).checksum);
  // The same state through the reader compare uses, then compaction folds it into the manifest.
  EXPECT_EQ(framesOf(readJobRecord(f.scratch / f.manifest)), (std::vector<double>{1, 2, 3}));
  next.compact();
  EXPECT_FALSE(fs::exists(f.scratch / f.journal));
  EXPECT_EQ(framesOf(parseManifest(readText(f.scratch / f.manifest), "m")),
            (std::vector<double>{1, 2, 3}));
}

TEST(Journal, DropsAndCompletionAreRecordsToo) {
  Folder f;
  Journal j = f.make();
  bool fresh = false;
  j.open(false, fresh);
  j.recordJob();
  j.append({JournalRecord::frame(entry(1)), JournalRecord::frame(entry(2)), JournalRecord::drop(1),
            JournalRecord::completed({0, "spot.pc2", 9, "x", {}})});
  Manifest m = j.load();
  EXPECT_EQ(framesOf(m), (std::vector<double>{2}));
  ASSERT_TRUE(m.complete);
  EXPECT_EQ(m.complete->file, "spot.pc2");
  j.append({JournalRecord::incomplete()});
  EXPECT_FALSE(j.load().complete);
}

// A power cut or a kill in the middle of a write leaves a torn last line: it is ignored, and the
// next append starts on a line of its own rather than gluing onto the torn one.
TEST(Journal, ATornLastLineIsIgnoredAndCutBeforeTheNextAppend) {
  Folder f;
  {
    Journal j = f.make();
    bool fresh = false;
    j.open(false, fresh);
    j.recordJob();
    j.append({JournalRecord::frame(entry(1))});
  }
  std::ofstream(f.scratch / f.journal, std::ios::app) << "{\"frame\":2,\"file\":\"spot.2.o";
  Journal j = f.make();
  bool fresh = false;
  EXPECT_EQ(framesOf(j.open(false, fresh)), (std::vector<double>{1}));
  j.append({JournalRecord::frame(entry(3))});
  EXPECT_EQ(framesOf(j.load()), (std::vector<double>{1, 3}));
  // A line whose checksum fails ends what is believed, as a torn one does.
  std::string text = readText(f.scratch / f.journal);
  text[text.rfind("spot.3") + 5] = '4';
  std::ofstream(f.scratch / f.journal, std::ios::trunc) << text;
  EXPECT_EQ(framesOf(j.load()), (std::vector<double>{1}));
}

// Compaction writes the manifest, then removes the journal. Killed between the two, the old
// journal is left beside a manifest it does not continue, and must not be applied again.
TEST(Journal, AJournalLeftFromBeforeACompactionIsIgnored) {
  Folder f;
  Journal j = f.make();
  bool fresh = false;
  j.open(false, fresh);
  j.recordJob();
  j.append({JournalRecord::frame(entry(1)), JournalRecord::frame(entry(2))});
  const std::string old_journal = readText(f.scratch / f.journal);
  j.append({JournalRecord::drop(2)});
  j.compact();
  std::ofstream(f.scratch / f.journal) << old_journal;  // as if the removal never happened
  EXPECT_EQ(framesOf(j.load()), (std::vector<double>{1}))
      << "frame 2 was dropped; it stays dropped";
  // And the next append replaces the stale journal instead of adding to it.
  j.append({JournalRecord::frame(entry(5))});
  EXPECT_EQ(framesOf(j.load()), (std::vector<double>{1, 5}));
}

// Issue 11 (4): two jobs in one folder mixed silently. Another job's record is refused, naming
// what differs, unless told to replace it; a run whose folder was taken over stops.
TEST(Journal, AnotherJobsRecordIsRefusedOrReplacedAndARunTakenOverStops) {
  Folder f;
  Journal a = f.make(job("00000000000000aa"));
  bool fresh = false;
  a.open(false, fresh);
  a.recordJob();
  a.append({JournalRecord::frame(entry(1))});
  Journal b = f.make(job("00000000000000cc"));
  try {
    b.open(false, fresh);
    FAIL() << "another job's record was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::CannotCreate);
    EXPECT_NE(std::string(e.what()).find("description"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--overwrite"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(b.open(true, fresh).frames.empty());
  EXPECT_TRUE(fresh);
  b.recordJob();
  try {
    a.append({JournalRecord::frame(entry(2))});
    FAIL() << "a run kept appending after its folder was taken over";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::CannotCreate);
    EXPECT_NE(std::string(e.what()).find("took the folder over"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(b.load().frames.empty());
}

TEST(Journal, ADamagedManifestIsNotTrustedUnlessReplaced) {
  Folder f;
  std::ofstream(f.scratch / f.manifest) << "{\"fcdeform_manifest\": 1, \"tool";
  Journal j = f.make();
  bool fresh = false;
  EXPECT_THROW(j.open(false, fresh), Error);
  j.open(true, fresh);
  EXPECT_TRUE(fresh);
}

// Chunks of one job append through journals of their own; a compaction by one of them
// (its run ended) does not lose what the others append afterwards.
TEST(Journal, ChunksAppendAcrossEachOthersCompactions) {
  Folder f;
  Journal a = f.make(), b = f.make();
  bool fresh = false;
  a.open(false, fresh);
  a.recordJob();
  b.open(false, fresh);
  EXPECT_FALSE(fresh);
  a.append({JournalRecord::frame(entry(1))});
  b.append({JournalRecord::frame(entry(2))});
  a.compact();
  b.append({JournalRecord::frame(entry(3))});
  a.append({JournalRecord::frame(entry(4))});
  EXPECT_EQ(framesOf(readJobRecord(f.scratch / f.manifest)), (std::vector<double>{1, 2, 3, 4}));
  b.compact();
  EXPECT_EQ(framesOf(parseManifest(readText(f.scratch / f.manifest), "m")),
            (std::vector<double>{1, 2, 3, 4}));
}

}  // namespace
}  // namespace fcd
