// Large arrays the PLY reader fills at once, backed by 2 MB pages where the kernel offers them
// (core/file_read's adviseHugePages): on this kind of virtual machine a 4 KB page fault costs
// about 4 us, and a 500k-vertex mesh's arrays take some 20,000 of them, more than the reading.
#pragma once

#include <cstddef>
#include <vector>

#include "core/file_read.h"

namespace fcd {

// Reserves room for |n| elements in |v| (empty, or all but its first page untouched) and asks
// for huge pages over it. Only advice: the contents are the same either way.
template <typename T>
void reserveOnHugePages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
}

}  // namespace fcd
