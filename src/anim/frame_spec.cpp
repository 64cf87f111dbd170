#include "anim/frame_spec.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <unordered_set>

#include "core/error.h"

namespace fcd {

namespace {

// Reads an optionally signed decimal number ("12", "-3", "1.25") at |pos|; false when there is
// none. No exponents, no "inf": a frame is typed as digits.
bool readNumber(const std::string& s, size_t& pos, double& out) {
  size_t end = pos;
  if (end < s.size() && s[end] == '-') ++end;
  const size_t digits = end;
  while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
  if (end == digits) return false;
  if (end < s.size() && s[end] == '.') {
    const size_t frac = ++end;
    while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
    if (end == frac) return false;
  }
  const auto r = std::from_chars(s.data() + pos, s.data() + end, out);
  if (r.ec != std::errc() || r.ptr != s.data() + end) return false;
  pos = end;
  return true;
}

// The step as typed: "2", "0.25".
std::string stepText(double step) {
  return frameText(step);
}

}  // namespace

FrameRange parseFrameSpec(const std::string& spec) {
  auto bad = [&](const std::string& why) {
    fail(ErrorKind::Usage, "--frames " + spec, why + " (expected N, A-B or A-BxK)");
  };
  size_t pos = 0;
  double a = 0, b = 0, k = 1;
  if (!readNumber(spec, pos, a)) bad("no frame number");
  b = a;
  if (pos < spec.size() && spec[pos] == '-') {
    ++pos;
    if (!readNumber(spec, pos, b)) bad("no end frame");
  }
  if (pos < spec.size() && spec[pos] == 'x') {
    ++pos;
    if (!readNumber(spec, pos, k)) bad("no step after x");
  }
  if (pos != spec.size()) bad("unexpected '" + spec.substr(pos) + "'");
  // Well-formed but beyond a limit: a data error (65) like the same range in a description.
  auto beyond = [&](const std::string& why) {
    fail(ErrorKind::DataInvalid, "--frames " + spec, why);
  };
  const double limit = kMaxFrameNumber;
  if (a < -limit || a > limit || b < -limit || b > limit)
    beyond("frame numbers must lie within -" + std::to_string(limit) + ".." +
           std::to_string(limit));
  if (b < a) bad("the end frame comes before the start");
  if (!(k > 0)) bad("the step must be positive");
  if (k > limit) beyond("the step exceeds " + std::to_string(kMaxFrameNumber));
  const double count = std::floor((b - a) / k + 1e-9) + 1;
  if (count > static_cast<double>(kMaxFramesPerRun))
    beyond(std::to_string(static_cast<long long>(count)) + " frames exceed the limit of " +
           std::to_string(kMaxFramesPerRun) + " per run");
  const FrameRange r{a, b, k};
  // Names carry three decimals: a frame between them could not be told from its neighbour.
  for (std::size_t i = 0; i < r.count(); ++i)
    if (!onMilliGrid(r.at(i))) {
      char text[32];
      std::snprintf(text, sizeof text, "%.10g", r.at(i));
      fail(ErrorKind::Usage, "--frames " + spec,
           std::string("frame ") + text +
               " is not a multiple of 0.001 (file names carry three decimals)");
    }
  return r;
}

std::vector<double> framesOf(const FrameRange& range) {
  std::vector<double> out;
  const std::size_t n = range.count();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(range.at(i));
  return out;
}

std::vector<double> parseFrameList(const std::string& text, std::size_t max_frames) {
  const auto run_limit = static_cast<std::size_t>(kMaxFramesPerRun);
  std::vector<double> frames;
  std::unordered_set<long long> seen;  // by thousandths: "1.5,1-2x0.5" gives 1.5 once
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? comma : comma - begin);
    if (item.empty()) fail(ErrorKind::Usage, "--frames " + text, "empty item in the frame list");
    const FrameRange r = parseFrameSpec(item);
    for (std::size_t i = 0; i < r.count(); ++i) {
      const double f = r.at(i);
      if (!seen.insert(frameMillis(f)).second) continue;
      if (frames.size() == max_frames && max_frames < run_limit)
        fail(ErrorKind::Usage, "--frames " + text,
             "more than " + std::to_string(max_frames) + " frames in one picture");
      if (frames.size() == run_limit)
        fail(ErrorKind::DataInvalid, "--frames " + text,
             "more than " + std::to_string(kMaxFramesPerRun) + " frames exceed the limit per run");
      frames.push_back(f);
    }
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return frames;
}

std::string rangeText(const FrameRange& r) {
  if (r.start == r.end) return frameText(r.start);
  std::string s = frameText(r.start) + "-" + frameText(r.end);
  return r.step == 1 ? s : s + "x" + stepText(r.step);
}

FrameSelection::FrameSelection(const FrameRange& range) : spec(rangeText(range)) {
  if (!(range.step > 0) || range.end < range.start) return;  // empty: planJob says so
  const double count = std::floor((range.end - range.start) / range.step + 1e-9) + 1;
  if (count > static_cast<double>(kMaxFramesPerRun))
    fail(ErrorKind::DataInvalid, "frames",
         std::to_string(static_cast<long long>(count)) + " frames exceed the limit of " +
             std::to_string(kMaxFramesPerRun) + " per run");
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
  std::vector<double> sorted = frames;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.size() == 1) return FrameRange{sorted[0], sorted[0], 1};
  // Evenly spaced in thousandths (the frames' own grid), so that "1,1.1,1.2" is one range.
  const long long first = frameMillis(sorted[0]);
  const long long step = frameMillis(sorted[1]) - first;
  for (size_t i = 2; i < sorted.size(); ++i)
    if (frameMillis(sorted[i]) - frameMillis(sorted[i - 1]) != step) return std::nullopt;
  // An integer step stays exact; a subframe step is the span's share, as a user would type it.
  const double k = step % 1000 == 0
                       ? static_cast<double>(step / 1000)
                       : (sorted.back() - sorted.front()) / static_cast<double>(sorted.size() - 1);
  return FrameRange{sorted.front(), sorted.back(), k};
}

}  // namespace fcd
