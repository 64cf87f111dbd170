// PC2: little-endian; "POINTCACHE2\0", int32 version 1, int32 points, float32 start frame,
// float32 sample rate (frames between samples), int32 samples, then the frames.
#include <cstring>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/formats/pc2/pc2.h"
#include "io/point_cache.h"

namespace fcd {

namespace {

std::string pc2Header(std::size_t points, const SequenceInfo& info) {
  std::string header("POINTCACHE2", 12);  // with its terminating zero
  appendI32(header, 1);
  appendI32(header, static_cast<std::int32_t>(points));
  appendF32(header, static_cast<float>(info.start));
  // Blender's Mesh Cache reads the rate as frames between samples, so 0.25 plays subframes; one
  // sample has no spacing, and 1 is what readers expect there.
  appendF32(header, static_cast<float>(info.frameCount() == 1 ? 1.0 : info.step));
  appendI32(header, static_cast<std::int32_t>(info.frameCount()));
  return header;
}

FrameSequence readPc2(const std::string& b, const std::string& label) {
  if (b.size() < 32 || std::memcmp(b.data(), "POINTCACHE2\0", 12) != 0)
    fail(ErrorKind::DataInvalid, label, "not a PC2 point cache (no POINTCACHE2 header)");
  const auto points = static_cast<std::int32_t>(readU32(b.data() + 16));
  const float start = readF32(b.data() + 20), rate = readF32(b.data() + 24);
  const auto samples = static_cast<std::int32_t>(readU32(b.data() + 28));
  if (points < 0 || samples < 0)
    fail(ErrorKind::DataInvalid, label, "negative counts in PC2 header");
  const auto p = static_cast<std::size_t>(points), n = static_cast<std::size_t>(samples);
  requirePointCacheSize(b, 32 + 12ull * p * n, label);
  FrameSequence s;
  s.points = p;
  for (std::size_t i = 0; i < n; ++i) s.times.push_back(start + static_cast<double>(i) * rate);
  s.frames = readPointCacheFrames(b, 32, n, p, false);
  return s;
}

}  // namespace

FormatDescriptor pc2Format() {
  FormatDescriptor f;
  f.name = "pc2";
  f.extensions = {"pc2"};
  f.title = "PC2";
  f.looks_like = [](std::string_view bytes) {
    return bytes.substr(0, 12) == std::string_view("POINTCACHE2\0", 12);
  };
  f.summary = "PC2 point cache, the whole sequence in one file (float32 positions only)";
  f.carries = pointCacheCarries();
  f.read_sequence = readPc2;
  f.fixed_frame_encoder = [](const Mesh& rest, const FormatOptions&) {
    return makePointCacheEncoder(rest, pc2Header, false);
  };
  return f;
}

}  // namespace fcd
