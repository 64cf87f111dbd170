#include "anim/frame_spec.h"

#include <algorithm>
#include <charconv>
#include <unordered_set>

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

std::vector<int> parseFrameList(const std::string& text, std::size_t max_frames) {
  const auto run_limit = static_cast<std::size_t>(kMaxFramesPerRun);
  std::vector<int> frames;
  std::unordered_set<int> seen;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? comma : comma - begin);
    if (item.empty()) fail(ErrorKind::Usage, "--frames " + text, "empty item in the frame list");
    const FrameRange r = parseFrameSpec(item);
    for (long long f = r.start; f <= r.end; f += r.step) {
      if (!seen.insert(static_cast<int>(f)).second) continue;
      if (frames.size() == max_frames && max_frames < run_limit)
        fail(ErrorKind::Usage, "--frames " + text,
             "more than " + std::to_string(max_frames) + " frames in one picture");
      if (frames.size() == run_limit)
        fail(ErrorKind::DataInvalid, "--frames " + text,
             "more than " + std::to_string(kMaxFramesPerRun) + " frames exceed the limit per run");
      frames.push_back(static_cast<int>(f));
    }
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return frames;
}

std::string rangeText(const FrameRange& r) {
  if (r.start == r.end) return std::to_string(r.start);
  std::string s = std::to_string(r.start) + "-" + std::to_string(r.end);
  return r.step == 1 ? s : s + "x" + std::to_string(r.step);
}

FrameSelection::FrameSelection(const FrameRange& range) : spec(rangeText(range)) {
  if (range.step < 1 || range.end < range.start) return;  // empty: planJob says so
  const long long count = (static_cast<long long>(range.end) - range.start) / range.step + 1;
  if (count > kMaxFramesPerRun)
    fail(ErrorKind::DataInvalid, "frames",
         std::to_string(count) + " frames exceed the limit of " + std::to_string(kMaxFramesPerRun) +
             " per run");
  frames = framesOf(range);
}

FrameSelection FrameSelection::parse(const std::string& text) {
  FrameSelection s;
  s.frames = parseFrameList(text);
  s.spec = text;
  return s;
}

std::optional<FrameRange> FrameSelection::asRange() const {
  if (frames.empty()) return std::nullopt;
  std::vector<int> sorted = frames;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.size() == 1) return FrameRange{sorted[0], sorted[0], 1};
  const long long step = static_cast<long long>(sorted[1]) - sorted[0];
  for (size_t i = 2; i < sorted.size(); ++i)
    if (static_cast<long long>(sorted[i]) - sorted[i - 1] != step) return std::nullopt;
  return FrameRange{sorted.front(), sorted.back(), static_cast<int>(step)};
}

}  // namespace fcd
