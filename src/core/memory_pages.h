// Advice on how memory is backed: large buffers a reader or a table fills at once. On this
// kind of virtual machine a 4 KB page fault costs about 4 us, and a 500k-vertex mesh's arrays
// take some 20,000 of them, more than the reading itself. Only advice: the contents are the
// same either way, and where the kernel refuses nothing changes but the speed.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace fcd {

// Asks the kernel to back the untouched memory [data, data + bytes) with 2 MB pages where it
// can (transparent huge pages in madvise mode): a large buffer then costs a page fault per 2 MB
// instead of per 4 KB when it is first written.
void adviseHugePages(const void* data, std::size_t bytes);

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

// |v| resized to |n| elements (zeroed), its memory advised to huge pages before the zeroing
// first touches it.
template <typename T>
void sizeOnHugePages(std::vector<T>& v, std::size_t n) {
  v.clear();
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  v.resize(n);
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
