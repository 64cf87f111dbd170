// Memory advice changes how pages are backed, never what they hold: buffers from the helpers
// keep every byte written to them, start zeroed where they say so, and the large ones start at a
// 2 MB boundary (so that no 4 KB page is left at an unaligned start).
#include "core/memory_pages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <span>

#include "core/vec.h"

namespace fcd {
namespace {

constexpr std::size_t kHuge = std::size_t{1} << 21;

TEST(MemoryPages, LargeBuffersStartAtAHugePageAndHoldWhatIsWritten) {
  for (const std::size_t bytes :
       {std::size_t{1}, std::size_t{4096}, kHuge - 1, kHuge, kHuge + 1, 5 * kHuge + 12345}) {
    auto b = allocateOnHugePages(bytes);
    ASSERT_NE(b.get(), nullptr);
    if (bytes >= kHuge) {
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.get()) % kHuge, 0u) << bytes;
      std::size_t nonzero = 0;  // a mapping of its own starts zeroed
      for (std::size_t i = 0; i < bytes; ++i) nonzero += b[i] != 0;
      EXPECT_EQ(nonzero, 0u) << bytes;
    }
    for (std::size_t i = 0; i < bytes; ++i) b[i] = static_cast<char>(i * 7 + 3);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < bytes; ++i) wrong += b[i] != static_cast<char>(i * 7 + 3);
    EXPECT_EQ(wrong, 0u) << bytes;
  }
}

TEST(MemoryPages, PageArrayIsZeroedEachTimeItIsSized) {
  PageArray<Vec3> a;
  EXPECT_TRUE(a.empty());
  const std::size_t n = 3 * kHuge / sizeof(Vec3) + 17;  // several huge pages and a ragged end
  a.assignZeroed(n);
  ASSERT_EQ(a.size(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_TRUE(a[i].x == 0 && a[i].y == 0 && a[i].z == 0) << i;
  for (Vec3& v : a) v = {1.5, -2, 3};
  const std::span<const Vec3> view = a;  // as the frame's views take it
  EXPECT_EQ(view.size(), n);
  EXPECT_EQ(view.data(), a.data());
  EXPECT_EQ(view[n - 1].y, -2.0);
  a.assignZeroed(5);
  ASSERT_EQ(a.size(), 5u);
  for (const Vec3& v : a) EXPECT_TRUE(v.x == 0 && v.y == 0 && v.z == 0);
  a.assignZeroed(0);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.begin(), a.end());
}

TEST(MemoryPages, MappingAheadKeepsWhatIsThere) {
  // Pages already written keep their bytes when mapped ahead (populating maps, never clears).
  std::vector<std::uint32_t> v(3 * kHuge / 4 + 999);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint32_t>(i * 2654435761u);
  populateEnds(v.data(), v.size() * sizeof(v[0]));
  populateForWriting(v.data(), v.size() * sizeof(v[0]));
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    wrong += v[i] != static_cast<std::uint32_t>(i * 2654435761u);
  EXPECT_EQ(wrong, 0u);
  // A vector sized on huge pages is as a resized one: |n| zeros, whatever it held.
  sizeOnHugePages(v, 5 * kHuge / 4 + 3);
  ASSERT_EQ(v.size(), 5 * kHuge / 4 + 3);
  std::size_t nonzero = 0;
  for (const std::uint32_t x : v) nonzero += x != 0;
  EXPECT_EQ(nonzero, 0u);
}

}  // namespace
}  // namespace fcd
