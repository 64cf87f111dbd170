#include "core/memory_pages.h"

namespace fcd {

void adviseHugePages(const void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  // Only advice: where the kernel has no huge pages, nothing changes but the speed.
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

void populateEnds(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto first = reinterpret_cast<std::uintptr_t>(data), last = first + bytes;
  const auto begin = (first + kHuge - 1) & ~(kHuge - 1), end = last & ~(kHuge - 1);
  if (end <= begin) return populateForWriting(data, bytes);  // no whole 2 MB page inside
  populateForWriting(data, begin - first);
  populateForWriting(reinterpret_cast<void*>(end), last - end);
}

std::unique_ptr<char[], FreeMemory> allocateOnHugePages(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{1} << 21;
  void* p = nullptr;
  if (bytes < kHuge) {
    p = std::malloc(bytes > 0 ? bytes : 1);
  } else {
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    p = std::aligned_alloc(kHuge, rounded);
    if (p) adviseHugePages(p, rounded);
  }
  if (!p) throw std::bad_alloc();
  return std::unique_ptr<char[], FreeMemory>(static_cast<char*>(p));
}

}  // namespace fcd
