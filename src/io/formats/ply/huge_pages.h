// Large arrays the PLY reader fills at once, backed by 2 MB pages where the kernel offers them
// (core/file_read's adviseHugePages): on this kind of virtual machine a 4 KB page fault costs
// about 4 us, and a 500k-vertex mesh's arrays take some 20,000 of them, more than the reading.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/file_read.h"

namespace fcd {

// Asks for huge pages over |bytes| at |data| (memory about to be filled, untouched), then maps
// all of it in one call (MADV_POPULATE_WRITE, Linux 5.14): the 4 KB pages at its ends, outside
// any whole 2 MB page, would otherwise cost a fault each. Only advice: the contents are the
// same either way.
inline void prepareForWriting(void* data, std::size_t bytes) {
  adviseHugePages(data, bytes);
#ifdef MADV_POPULATE_WRITE
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(kPage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes + kPage - 1) & ~(kPage - 1);
  if (bytes > 0) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#endif
}

// Reserves room for |n| elements in |v| (empty, or holding a few elements) and prepares it for
// writing.
template <typename T>
void reserveOnHugePages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  prepareForWriting(v.data(), n * sizeof(T));
}

// Maps the pages of |bytes| (a mapped file) in one call rather than a fault per few pages as a
// reader walks them. Only advice: where the kernel lacks MADV_POPULATE_READ (before Linux 5.14)
// or the bytes are not a mapping, nothing changes.
inline void prefault(std::string_view bytes) {
#ifdef MADV_POPULATE_READ
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = reinterpret_cast<std::uintptr_t>(bytes.data()) & ~(kPage - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(bytes.data()) + bytes.size();
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_READ);
#else
  (void)bytes;
#endif
}

}  // namespace fcd
