#include "core/memory_pages.h"

#include <cstdlib>
#include <new>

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

void FreeMemory::operator()(char* p) const noexcept {
  if (mapped > 0)
    ::munmap(p, mapped);
  else
    std::free(p);
}

PageMemory allocateOnHugePages(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{1} << 21;
  if (bytes < kHuge) {
    void* p = std::malloc(bytes > 0 ? bytes : 1);
    if (!p) throw std::bad_alloc();
    return PageMemory(static_cast<char*>(p), FreeMemory{0});
  }
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  // A mapping one huge page longer, cut to the 2 MB boundaries inside it.
  void* m =
      ::mmap(nullptr, rounded + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<std::uintptr_t>(m);
  const auto begin = (base + kHuge - 1) & ~std::uintptr_t{kHuge - 1};
  if (begin > base) ::munmap(m, begin - base);
  if (const std::uintptr_t end = begin + rounded; end < base + rounded + kHuge)
    ::munmap(reinterpret_cast<void*>(end), base + rounded + kHuge - end);
  adviseHugePages(reinterpret_cast<void*>(begin), rounded);
  return PageMemory(reinterpret_cast<char*>(begin), FreeMemory{rounded});
}

}  // namespace fcd
