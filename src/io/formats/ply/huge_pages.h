// Large arrays the PLY reader fills at once, backed by 2 MB pages where the kernel offers them
// (transparent huge pages in "madvise" mode): on this virtual machine a 4 KB page fault costs
// about 4 us, and a 500k-vertex mesh's arrays take some 20,000 of them, more than the reading.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fcd {

// Asks for huge pages over the 2 MB-aligned part of |bytes| at |data|, before anything touches
// it. Only a request: the contents are the same either way.
inline void adviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  if (bytes < 2 * kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// Reserves room for |n| elements in |v| (empty, or all but its first page untouched) and asks
// for huge pages over it.
template <typename T>
void reserveOnHugePages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
}

}  // namespace fcd
