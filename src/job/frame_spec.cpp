#include "job/frame_spec.h"

#include <charconv>

#include "core/error.h"

namespace fcd {

namespace {

// Reads an optionally signed integer at |pos|; false when there is none.
bool readInt(const std::string& s, size_t& pos, long long& out) {
  const char* begin = s.data() + pos;
  const auto r = std::from_chars(begin, s.data() + s.size(), out);
  if (r.ec != std::errc()) return false;
  pos += static_cast<size_t>(r.ptr - begin);
  return true;
}

}  // namespace

FrameRange parseFrameSpec(const std::string& spec) {
  auto bad = [&](const std::string& why) {
    fail(ErrorKind::Usage, "--frames " + spec, why + " (expected N, A-B or A-BxK)");
  };
  size_t pos = 0;
  long long a = 0, b = 0, k = 1;
  if (!readInt(spec, pos, a)) bad("no frame number");
  b = a;
  if (pos < spec.size() && spec[pos] == '-') {
    ++pos;
    if (!readInt(spec, pos, b)) bad("no end frame");
  }
  if (pos < spec.size() && spec[pos] == 'x') {
    ++pos;
    if (!readInt(spec, pos, k)) bad("no step after x");
  }
  if (pos != spec.size()) bad("unexpected '" + spec.substr(pos) + "'");
  const long long limit = 1 << 30;
  if (a < -limit || a > limit || b < -limit || b > limit) bad("frame number out of range");
  if (b < a) bad("the end frame comes before the start");
  if (k < 1 || k > limit) bad("the step must be at least 1");
  if ((b - a) / k + 1 > kMaxFramesPerRun)
    bad("more than " + std::to_string(kMaxFramesPerRun) + " frames");
  return {static_cast<int>(a), static_cast<int>(b), static_cast<int>(k)};
}

std::vector<int> framesOf(const FrameRange& range) {
  std::vector<int> out;
  for (long long f = range.start; f <= range.end; f += range.step)
    out.push_back(static_cast<int>(f));
  return out;
}

}  // namespace fcd
