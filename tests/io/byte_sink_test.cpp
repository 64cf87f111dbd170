#include "io/byte_sink.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/checksum.h"
#include "fsys/atomic_file.h"
#include "fsys/dir.h"
#include "support/golden.h"

namespace fcd {
namespace {

// Some lines through reserve/commit and some large spans through append, as the OBJ writer
// does.
void fill(ByteSink& sink) {
  for (int i = 0; i < 5000; ++i) {
    char* p = sink.reserve(40);
    const int n = std::snprintf(p, 40, "v %d %d %d\n", i, 2 * i, 3 * i);
    sink.commit(p + n);
    if (i % 1000 == 999) sink.append(std::string(3000 + i, 'a' + i % 26));
    // Spans of several chunks, as a frame's face text, go to the drain where they are.
    if (i == 2500 || i == 2501) sink.append(std::string(15000 + 7 * i, 'A' + i % 26));
  }
}

TEST(ByteSink, DrainedPiecesAreTheCollectedBytes) {
  std::string collected = "kept:";
  {
    ByteSink sink(collected);
    fill(sink);
    sink.flush();
    EXPECT_EQ(sink.size(), collected.size() - 5);
  }
  ASSERT_EQ(collected.substr(0, 5), "kept:") << "a collecting sink appends";

  std::string joined;
  std::size_t pieces = 0, largest = 0;
  ByteSink sink(
      [&](std::string_view piece) {
        joined += piece;
        ++pieces;
        largest = std::max(largest, piece.size());
      },
      4096);
  fill(sink);
  sink.flush();
  EXPECT_EQ(joined, collected.substr(5));
  EXPECT_EQ(sink.size(), joined.size());
  EXPECT_LE(largest, 4096u) << "pieces stay within the chunk";
  EXPECT_GT(pieces, joined.size() / 4096) << "the bytes go out as the buffer fills";
}

TEST(ByteSink, StreamedChecksumIsTheWholeChecksum) {
  std::string all;
  ByteSink collect(all);
  fill(collect);
  collect.flush();
  Checksum sum;
  ByteSink sink([&](std::string_view piece) { sum.update(piece); }, 1000);
  fill(sink);
  sink.flush();
  EXPECT_EQ(sum.hex(), checksumHex(all));
  EXPECT_EQ(checksumHex(""), "ef46db3751d8e999") << "XXH64 of nothing, as xxhsum -H1 prints it";
}

// Drained on a helper thread, the drain sees the same pieces in the same order as on the
// caller's (the reference: a collecting sink), only ever one at a time, and everything before
// flush() returns.
TEST(ByteSink, AHelperDrainsTheSamePiecesInOrder) {
  std::string all;
  ByteSink collect(all);
  fill(collect);
  collect.flush();
  for (const std::size_t chunk : {std::size_t{4096}, std::size_t{10000}, std::size_t{1} << 16}) {
    std::vector<std::string> caller, helper;
    {
      ByteSink sink([&](std::string_view piece) { caller.emplace_back(piece); }, chunk);
      fill(sink);
      sink.flush();
    }
    std::atomic<int> inside{0};
    bool overlapped = false, elsewhere = false;
    const std::thread::id me = std::this_thread::get_id();
    std::string joined;
    ByteSink sink(
        [&](std::string_view piece) {
          overlapped = overlapped || inside.fetch_add(1) != 0;
          elsewhere = elsewhere || std::this_thread::get_id() != me;
          helper.emplace_back(piece);
          joined += piece;
          inside.fetch_sub(1);
        },
        chunk, ByteSink::DrainOn::kHelper);
    fill(sink);
    sink.flush();
    EXPECT_EQ(joined, all) << chunk << ": every byte, once, in order, by flush()";
    EXPECT_EQ(helper, caller) << chunk << ": the same pieces";
    EXPECT_EQ(sink.size(), all.size());
    EXPECT_FALSE(overlapped) << "one piece at a time";
    EXPECT_TRUE(elsewhere) << "drained on the helper";
  }
}

TEST(ByteSink, WhatTheHelpersDrainThrowsReachesTheCaller) {
  int calls = 0;
  ByteSink sink(
      [&](std::string_view) {
        if (++calls == 2) throw std::runtime_error("disk full");
      },
      4096, ByteSink::DrainOn::kHelper);
  EXPECT_THROW(
      {
        fill(sink);
        sink.flush();
      },
      std::runtime_error);
  EXPECT_THROW(sink.flush(), std::runtime_error) << "and stays thrown";
}

TEST(AtomicFile, NothingAppearsUntilPublishedAndNothingStaysWithout) {
  const test::ScratchDir scratch("atomic_file");
  const Dir dir(scratch.path());
  const std::string path = scratch / "out.obj";
  {
    AtomicFile file(dir, "out.obj");
    file.write("half a frame");
    EXPECT_FALSE(std::filesystem::exists(path));
    const std::vector<std::string> names = test::listDir(scratch.path());
    ASSERT_EQ(names.size(), 1u);
    EXPECT_EQ(names[0].rfind(".out.obj.tmp-", 0), 0u) << names[0];
  }  // destroyed without publish, as when an exception passes
  EXPECT_TRUE(test::listDir(scratch.path()).empty());
  {
    AtomicFile file(dir, "out.obj");
    file.write("whole ");
    file.write("frame");
    file.close();
    EXPECT_FALSE(std::filesystem::exists(path));  // closed is not published
    file.publish();
  }
  EXPECT_EQ(test::readText(path), "whole frame");
  EXPECT_EQ(test::listDir(scratch.path()).size(), 1u);
}

}  // namespace
}  // namespace fcd
