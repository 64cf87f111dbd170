#include "render/frame_list.h"

#include <algorithm>
#include <cmath>

namespace fcd {

std::vector<double> spreadFrames(const FrameRange& range, int count) {
  const auto n = static_cast<long long>(range.count());
  std::vector<double> out;
  if (n <= count || count == 1) {
    for (long long i = 0; i < std::min<long long>(n, count); ++i)
      out.push_back(range.at(static_cast<std::size_t>(i)));
    return out;
  }
  for (int i = 0; i < count; ++i) {
    const long long index = std::llround(static_cast<double>(i) * static_cast<double>(n - 1) /
                                         static_cast<double>(count - 1));
    out.push_back(range.at(static_cast<std::size_t>(index)));
  }
  return out;
}

}  // namespace fcd
