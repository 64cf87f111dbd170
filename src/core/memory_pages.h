// Advice on how memory is backed: large buffers a reader or a table fills at once. On this
// kind of virtual machine a 4 KB page fault costs about 4 us, and a 500k-vertex mesh's arrays
// take some 20,000 of them, more than the reading itself. Only advice: the contents are the
// same either way, and where the kernel refuses nothing changes but the speed.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <string_view>
#include <type_traits>
#include <vector>

namespace fcd {

// Asks the kernel to back the untouched memory [data, data + bytes) with 2 MB pages where it
// can (transparent huge pages in madvise mode): a large buffer then costs a page fault per 2 MB
// instead of per 4 KB when it is first written.
void adviseHugePages(const void* data, std::size_t bytes);

// Maps the 4 KB pages of |bytes| at |data| (untouched memory about to be written) in one call
// (MADV_POPULATE_WRITE) instead of a fault each; nothing where the kernel lacks it.
inline void populateForWriting(void* data, std::size_t bytes) {
#ifdef MADV_POPULATE_WRITE
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(kPage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes + kPage - 1) & ~(kPage - 1);
  if (bytes > 0) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
  (void)data;
  (void)bytes;
#endif
}

// Asks for huge pages over |bytes| at |data| (memory about to be filled, untouched), then maps
// all of it in one call (MADV_POPULATE_WRITE, Linux 5.14): the 4 KB pages at its ends, outside
// any whole 2 MB page, would otherwise cost a fault each. Only advice: the contents are the
// same either way.
inline void prepareForWriting(void* data, std::size_t bytes) {
  adviseHugePages(data, bytes);
  populateForWriting(data, bytes);
}

// Maps, in one call each, the 4 KB pages at the ends of [data, data + bytes) that lie outside
// its whole 2 MB pages (those adviseHugePages leaves to 4 KB pages).
void populateEnds(void* data, std::size_t bytes);

// Reserves room for |n| elements in |v| (empty, or holding a few elements) and prepares it for
// writing.
template <typename T>
void reserveOnHugePages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  prepareForWriting(v.data(), n * sizeof(T));
}

// |v| resized to |n| elements (zeroed), its memory advised to huge pages before the zeroing
// first touches it, and the 4 KB pages at its unaligned ends mapped in a call each.
template <typename T>
void sizeOnHugePages(std::vector<T>& v, std::size_t n) {
  v.clear();
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  populateEnds(v.data(), n * sizeof(T));
  v.resize(n);
}

// Frees memory from allocateOnHugePages: a mapping of its own from 2 MB on, else malloc's.
struct FreeMemory {
  std::size_t mapped = 0;  // the mapping's bytes; 0: from malloc
  void operator()(char* p) const noexcept;
};
using PageMemory = std::unique_ptr<char[], FreeMemory>;

// |bytes| of memory: from 2 MB on a mapping of its own, zeroed (by the kernel, page by page as
// it is first touched, so that the touching may be split over threads), starting at a 2 MB
// boundary, a whole number of 2 MB pages, advised to huge pages: every page it touches is one
// (an unaligned buffer's ends take a 4 KB fault per page). Below 2 MB from malloc, not
// initialised. Throws std::bad_alloc.
PageMemory allocateOnHugePages(std::size_t bytes);

// A fixed-size array of trivially copyable elements on memory from allocateOnHugePages: the
// large buffers a run fills once and rewrites every frame (a frame's positions). Converts to
// a span like a vector.
template <typename T>
class PageArray {
 public:
  PageArray() = default;

  // |n| elements, zeroed (as a resized vector's are).
  void assignZeroed(std::size_t n) {
    data_.reset();
    size_ = 0;
    if (n == 0) return;
    data_ = allocateOnHugePages(n * sizeof(T));
    // A mapping of its own is zero already (and untouched: the first writer clears its pages).
    if (data_.get_deleter().mapped == 0)
      std::uninitialized_value_construct_n(reinterpret_cast<T*>(data_.get()), n);
    size_ = n;
  }

  T* data() { return reinterpret_cast<T*>(data_.get()); }
  const T* data() const { return reinterpret_cast<const T*>(data_.get()); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T* begin() { return data(); }
  T* end() { return data() + size_; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size_; }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& operator[](std::size_t i) const { return data()[i]; }

 private:
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
  PageMemory data_;
  std::size_t size_ = 0;
};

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
