// MDD: big-endian; int32 frames, int32 points, float32 time per frame in seconds, then the
// frames.
#include "io/formats/mdd/mdd.h"
#include "core/error.h"
#include "io/byte_order.h"
#include "io/point_cache.h"

namespace fcd {

namespace {

std::string mddHeader(std::size_t points, const SequenceInfo& info) {
  const std::size_t frames = info.frameCount();
  std::string header;
  appendI32(header, static_cast<std::int32_t>(frames), true);
  appendI32(header, static_cast<std::int32_t>(points), true);
  for (std::size_t i = 0; i < frames; ++i)
    appendF32(header, static_cast<float>(info.frameAt(i) / info.fps), true);
  return header;
}

FrameSequence readMdd(const std::string& b, const std::string& label) {
  if (b.size() < 8) fail(ErrorKind::DataInvalid, label, "not an MDD point cache (too short)");
  const auto frames = static_cast<std::int32_t>(readU32(b.data(), true));
  const auto points = static_cast<std::int32_t>(readU32(b.data() + 4, true));
  if (frames < 0 || points < 0)
    fail(ErrorKind::DataInvalid, label, "negative counts in MDD header");
  const auto f = static_cast<std::size_t>(frames), p = static_cast<std::size_t>(points);
  requirePointCacheSize(b, 8 + 4ull * f + 12ull * f * p, label);
  FrameSequence s;
  s.points = p;
  for (std::size_t i = 0; i < f; ++i) s.times.push_back(readF32(b.data() + 8 + 4 * i, true));
  s.frames = readPointCacheFrames(b, 8 + 4 * f, f, p, true);
  return s;
}

}  // namespace

FormatDescriptor mddFormat() {
  FormatDescriptor f;
  f.name = "mdd";
  f.extensions = {"mdd"};
  f.title = "MDD";
  f.summary = "MDD point cache, the whole sequence in one file (big-endian float32 positions)";
  f.carries = pointCacheCarries();
  f.read_sequence = readMdd;
  f.fixed_frame_encoder = [](const Mesh& rest, const FormatOptions&) {
    return makePointCacheEncoder(rest, mddHeader, true);
  };
  return f;
}

}  // namespace fcd
