#include "render/frame_list.h"

#include <algorithm>
#include <cmath>

namespace fcd {

std::vector<int> spreadFrames(const FrameRange& range, int count) {
  const long long n = (static_cast<long long>(range.end) - range.start) / range.step + 1;
  std::vector<int> out;
  if (n <= count || count == 1) {
    for (long long i = 0; i < std::min<long long>(n, count); ++i)
      out.push_back(static_cast<int>(range.start + i * range.step));
    return out;
  }
  for (int i = 0; i < count; ++i) {
    const long long index = std::llround(static_cast<double>(i) * static_cast<double>(n - 1) /
                                         static_cast<double>(count - 1));
    out.push_back(static_cast<int>(range.start + index * range.step));
  }
  return out;
}

}  // namespace fcd
