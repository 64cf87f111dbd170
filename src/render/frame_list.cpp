#include "render/frame_list.h"

#include <algorithm>
#include <cmath>

#include "anim/frame_spec.h"
#include "core/error.h"

namespace fcd {

std::vector<int> parseFrameList(const std::string& text, std::size_t max_frames) {
  std::vector<int> frames;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? comma : comma - begin);
    if (item.empty()) fail(ErrorKind::Usage, "--frames " + text, "empty item in the frame list");
    const FrameRange r = parseFrameSpec(item);
    for (long long f = r.start; f <= r.end; f += r.step) {
      if (std::find(frames.begin(), frames.end(), f) != frames.end()) continue;
      if (frames.size() == max_frames)
        fail(ErrorKind::Usage, "--frames " + text,
             "more than " + std::to_string(max_frames) + " frames in one picture");
      frames.push_back(static_cast<int>(f));
    }
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return frames;
}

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
