// MDD: big-endian; int32 frames, int32 points, float32 time per frame in seconds, then the
// frames.
#include "io/byte_order.h"
#include "io/formats/mdd/mdd.h"
#include "io/point_cache_encoding.h"

namespace fcd {

namespace {

std::string mddHeader(const Mesh& rest, const SequenceInfo& info) {
  const std::size_t frames = info.frameCount();
  std::string header;
  appendI32(header, static_cast<std::int32_t>(frames), true);
  appendI32(header, static_cast<std::int32_t>(rest.positions.size()), true);
  for (std::size_t i = 0; i < frames; ++i)
    appendF32(header,
              static_cast<float>((info.start + static_cast<double>(i) * info.step) / info.fps),
              true);
  return header;
}

}  // namespace

FormatDescriptor mddFormat() {
  FormatDescriptor f;
  f.name = "mdd";
  f.extensions = {"mdd"};
  f.summary = "MDD point cache, the whole sequence in one file (big-endian float32 positions)";
  f.carries = pointCacheCarries();
  f.fixed_frame_encoder = [](const WriteOptions&) {
    return makePointCacheEncoder(mddHeader, true);
  };
  return f;
}

}  // namespace fcd
