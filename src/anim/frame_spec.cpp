#include "anim/frame_spec.h"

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
  // Well-formed but beyond a limit: a data error (65) like the same range in a description.
  auto beyond = [&](const std::string& why) {
    fail(ErrorKind::DataInvalid, "--frames " + spec, why);
  };
  const long long limit = kMaxFrameNumber;
  if (a < -limit || a > limit || b < -limit || b > limit)
    beyond("frame numbers must lie within -" + std::to_string(limit) + ".." +
           std::to_string(limit));
  if (b < a) bad("the end frame comes before the start");
  if (k < 1) bad("the step must be at least 1");
  if (k > limit) beyond("the step exceeds " + std::to_string(limit));
  if ((b - a) / k + 1 > kMaxFramesPerRun)
    beyond(std::to_string((b - a) / k + 1) + " frames exceed the limit of " +
           std::to_string(kMaxFramesPerRun) + " per run");
  return {static_cast<int>(a), static_cast<int>(b), static_cast<int>(k)};
}

std::vector<int> framesOf(const FrameRange& range) {
  std::vector<int> out;
  for (long long f = range.start; f <= range.end; f += range.step)
    out.push_back(static_cast<int>(f));
  return out;
}

}  // namespace fcd
