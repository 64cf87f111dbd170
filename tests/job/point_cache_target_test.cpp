// The point-cache output as the chunks of a job meet it: issue 11 (2, 3, 5) in-process.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compare/compare.h"
#include "core/checksum.h"
#include "core/error.h"
#include "fsys/dir.h"
#include "fsys/folder_lock.h"
#include "io/format.h"
#include "job/deform_job.h"
#include "record/journal.h"
#include "support/golden.h"

namespace fcd {
namespace {

namespace fs = std::filesystem;
using test::listDir;
using test::readText;
using test::ScratchDir;
using test::testdata;

DeformOptions cacheJob(const std::string& out, const std::string& format = "pc2") {
  DeformOptions o;
  o.animation_path = testdata("anim/taper_twist.json");
  o.mesh_path = testdata("meshes/spot.obj");
  o.out_dir = out;
  o.format = format;
  o.frames = FrameRange{1, 12, 1};
  o.threads = 2;
  return o;
}

struct Reference {
  ScratchDir dir{"pc-ref"};
  std::string pc2, mdd;
  Reference() {
    Diagnostics diag;
    runDeform(cacheJob(dir.str()), builtinFormats(), diag);
    runDeform(cacheJob(dir.str(), "mdd"), builtinFormats(), diag);
    pc2 = readText(dir / "spot.pc2");
    mdd = readText(dir / "spot.mdd");
  }
};

const Reference& reference() {
  static const Reference r;
  return r;
}

DeformResult run(DeformOptions o, std::vector<double>* written = nullptr) {
  Diagnostics diag;
  return runDeform(o, builtinFormats(), diag, [&](const FrameWritten& f) {
    if (written && !f.skipped) written->push_back(f.frame);
  });
}

// Issue 11 (2): four chunks one after another, no flags, and the .pc2 never appeared.
TEST(PointCacheTarget, ChunksOneAfterAnotherCompleteTheFile) {
  for (const char* format : {"pc2", "mdd"}) {
    ScratchDir out("pc-chunks");
    for (int i : {2, 4, 1, 3}) {
      DeformOptions o = cacheJob(out.str(), format);
      o.chunk = Chunk{i, 4};
      const DeformResult r = run(o);
      EXPECT_EQ(r.files.empty(), i != 3) << "complete only with the last chunk";
      EXPECT_EQ(fs::exists(out / (std::string("spot.") + format)), i == 3);
    }
    EXPECT_EQ(readText(out / (std::string("spot.") + format)),
              std::string(format) == "pc2" ? reference().pc2 : reference().mdd);
    EXPECT_EQ(listDir(out.path()),
              (std::vector<std::string>{std::string("spot.") + format,
                                        std::string("spot.") + format + ".manifest.json"}));
    const Manifest m = readJobRecord(out / (std::string("spot.") + format + ".manifest.json"));
    ASSERT_TRUE(m.complete);
    EXPECT_EQ(m.complete->checksum, checksumHex(readText(out / (std::string("spot.") + format))));
    EXPECT_EQ(m.frames.size(), 12u);
  }
}

// Issue 11 (2): --overwrite chunks on a complete cache zeroed the frames of the others.
TEST(PointCacheTarget, OverwriteChunksOnACompleteCacheGiveItsBytes) {
  ScratchDir out("pc-ow");
  run(cacheJob(out.str()));
  for (int i : {1, 3, 2, 4}) {
    DeformOptions o = cacheJob(out.str());
    o.chunk = Chunk{i, 4};
    o.overwrite = true;
    std::vector<double> written;
    run(o, &written);
    EXPECT_EQ(written.size(), 3u) << "--overwrite writes the chunk's frames";
    EXPECT_EQ(readText(out / "spot.pc2"), reference().pc2) << "after chunk " << i;
  }
}

// Issue 11 (3): --resume kept a truncated, byte-flipped or foreign cache.
TEST(PointCacheTarget, ResumeRewritesTheFramesADamagedCacheGotWrong) {
  ScratchDir out("pc-damage");
  run(cacheJob(out.str()));
  const std::string path = out / "spot.pc2";
  const std::size_t frame_bytes = 2930 * 12, header = 32;
  DeformOptions resume = cacheJob(out.str());
  resume.resume = true;

  std::vector<double> written;
  run(resume, &written);
  EXPECT_TRUE(written.empty()) << "a whole cache is kept";

  std::string bytes = reference().pc2;
  bytes[header + 4 * frame_bytes + 100] ^= 0x40;  // inside frame 5
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  written.clear();
  run(resume, &written);
  EXPECT_EQ(written, (std::vector<double>{5}));
  EXPECT_EQ(readText(path), reference().pc2);

  fs::resize_file(path, header + 7 * frame_bytes + 10);  // frames 8 to 12 lost, 8 torn
  written.clear();
  run(resume, &written);
  EXPECT_EQ(written, (std::vector<double>{8, 9, 10, 11, 12}));
  EXPECT_EQ(readText(path), reference().pc2);

  // Another job's cache copied over it: the frames whose bytes differ are rewritten (frame 1,
  // the rest pose in both, is the same).
  DeformOptions other = cacheJob(out.str());
  other.animation_path = testdata("anim/twist.json");
  ScratchDir elsewhere("pc-other");
  other.out_dir = elsewhere.str();
  run(other);
  const std::string foreign = readText(elsewhere / "spot.pc2");
  std::vector<double> differing;
  for (int f = 1; f <= 12; ++f)
    if (foreign.compare(header + (f - 1) * frame_bytes, frame_bytes, reference().pc2,
                        header + (f - 1) * frame_bytes, frame_bytes) != 0)
      differing.push_back(f);
  ASSERT_GE(differing.size(), 10u);
  fs::copy_file(elsewhere / "spot.pc2", path, fs::copy_options::overwrite_existing);
  written.clear();
  run(resume, &written);
  EXPECT_EQ(written, differing);
  EXPECT_EQ(readText(path), reference().pc2);
}

// A chunk killed between claiming its frames and writing them leaves claims the file does not
// hold. The run that completes the set checks every frame before it renames the file.
TEST(PointCacheTarget, ClaimsTheFileDoesNotHoldAreNotCompletedButResumed) {
  ScratchDir out("pc-claims");
  DeformOptions first = cacheJob(out.str());
  first.chunk = Chunk{1, 2};
  run(first);
  {
    // Chunk 2's claims, as a killed chunk 2 would leave them: right sizes, no bytes.
    const Dir dir(out.str());
    Manifest identity = readJobRecord(out / "spot.pc2.manifest.json");
    Journal journal(dir, "spot.pc2.manifest.json", identity);
    const FolderLock lock(dir);
    std::vector<JournalRecord> claims;
    for (int f = 7; f <= 12; ++f)
      claims.push_back(JournalRecord::frame({static_cast<double>(f), "spot.pc2", 2930 * 12,
                                             "0123456789abcdef", 32u + (f - 1) * 2930u * 12u}));
    journal.append(claims);
  }
  DeformOptions again = first;  // a run that finds every frame claimed
  again.resume = true;
  const DeformResult r = run(again);
  EXPECT_TRUE(r.files.empty());
  EXPECT_FALSE(fs::exists(out / "spot.pc2")) << "a file with frames missing was completed";
  DeformOptions second = cacheJob(out.str());
  second.chunk = Chunk{2, 2};
  second.resume = true;
  std::vector<double> written;
  run(second, &written);
  EXPECT_EQ(written, (std::vector<double>{7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(readText(out / "spot.pc2"), reference().pc2);
}

// Issue 11 (5): an OBJ sequence and a PC2 of one mesh shared one manifest.
TEST(PointCacheTarget, AnObjSequenceAndACacheOfOneMeshKeepApart) {
  ScratchDir out("pc-obj");
  DeformOptions pc2 = cacheJob(out.str());
  pc2.chunk = Chunk{1, 2};
  run(pc2);
  DeformOptions obj = cacheJob(out.str(), "obj");
  run(obj);
  pc2.chunk = Chunk{2, 2};
  run(pc2);
  EXPECT_EQ(readText(out / "spot.pc2"), reference().pc2);
  obj.resume = true;
  std::vector<double> written;
  run(obj, &written);
  EXPECT_TRUE(written.empty()) << "the PC2 run made the OBJ sequence be redone";
  EXPECT_EQ(readJobRecord(out / "spot.obj.manifest.json").frames.size(), 12u);
}

// compare reads a point cache's manifest as the cache it vouches for.
TEST(PointCacheTarget, CompareReadsACachesManifest) {
  ScratchDir a("pc-cmp-a"), b("pc-cmp-b");
  run(cacheJob(a.str()));
  DeformOptions other = cacheJob(b.str());
  other.animation_path = testdata("anim/twist.json");
  run(other);
  Diagnostics diag;
  const CompareReport same =
      compareInputs(a / "spot.pc2.manifest.json", reference().dir / "spot.pc2.manifest.json", {},
                    builtinFormats(), diag);
  EXPECT_EQ(same.frames.size(), 12u);
  EXPECT_TRUE(same.within());
  const CompareReport differ = compareInputs(
      a / "spot.pc2.manifest.json", b / "spot.pc2.manifest.json", {}, builtinFormats(), diag);
  EXPECT_FALSE(differ.within());
}

TEST(PointCacheTarget, ARunOfOwnFramesAlreadyInTheFileIsRefused) {
  ScratchDir out("pc-again");
  DeformOptions o = cacheJob(out.str());
  o.chunk = Chunk{1, 2};
  run(o);
  try {
    run(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::CannotCreate);
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
}

// A whole run sums the file as it writes it instead of reading it back: the manifest's
// checksum is still that of the file's bytes, summed here independently, for both formats.
TEST(PointCacheTarget, AWholeRunRecordsTheChecksumOfItsBytes) {
  for (const char* format : {"pc2", "mdd"}) {
    ScratchDir out("pc-whole");
    const DeformResult r = run(cacheJob(out.str(), format));
    const std::string name = std::string("spot.") + format;
    ASSERT_EQ(r.files.size(), 1u);
    const std::string bytes = readText(out / name);
    EXPECT_EQ(bytes, std::string(format) == "pc2" ? reference().pc2 : reference().mdd);
    const Manifest m = readJobRecord(out / (name + ".manifest.json"));
    ASSERT_TRUE(m.complete);
    EXPECT_EQ(m.complete->bytes, bytes.size());
    EXPECT_EQ(m.complete->checksum, checksumHex(bytes));
  }
}

// ... but it still believes only claims of the bytes it wrote: a claim made meanwhile (by a
// chunk killed before its write) that the file does not hold keeps the file from completing.
TEST(PointCacheTarget, AWholeRunDoesNotCompleteOverAClaimItDidNotWrite) {
  ScratchDir out("pc-whole-claim");
  DeformOptions o = cacheJob(out.str());
  Diagnostics diag;
  bool claimed = false;
  const DeformResult r = runDeform(o, builtinFormats(), diag, [&](const FrameWritten& f) {
    if (claimed || f.frame != 12) return;
    claimed = true;
    const Dir dir(out.str());
    const Manifest identity = readJobRecord(out / "spot.pc2.manifest.json");
    Journal journal(dir, "spot.pc2.manifest.json", identity);
    const FolderLock lock(dir);
    journal.append({JournalRecord::frame(
        {5, "spot.pc2", 2930 * 12, "0123456789abcdef", 32u + 4u * 2930u * 12u})});
  });
  ASSERT_TRUE(claimed);
  EXPECT_TRUE(r.files.empty());
  EXPECT_FALSE(fs::exists(out / "spot.pc2")) << "completed over a claim the file does not hold";
  o.resume = true;
  std::vector<double> written;
  run(o, &written);
  EXPECT_EQ(written, std::vector<double>{5});
  EXPECT_EQ(readText(out / "spot.pc2"), reference().pc2);
}

}  // namespace
}  // namespace fcd
