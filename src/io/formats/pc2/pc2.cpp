// PC2: little-endian; "POINTCACHE2\0", int32 version 1, int32 points, float32 start frame,
// float32 sample rate (frames between samples), int32 samples, then the frames.
#include "io/byte_order.h"
#include "io/formats/pc2/pc2.h"
#include "io/point_cache_encoding.h"

namespace fcd {

namespace {

std::string pc2Header(const Mesh& rest, const SequenceInfo& info) {
  std::string header("POINTCACHE2", 12);  // with its terminating zero
  appendI32(header, 1);
  appendI32(header, static_cast<std::int32_t>(rest.positions.size()));
  appendF32(header, static_cast<float>(info.start));
  appendF32(header, static_cast<float>(info.step));
  appendI32(header, static_cast<std::int32_t>(info.frameCount()));
  return header;
}

}  // namespace

FormatDescriptor pc2Format() {
  FormatDescriptor f;
  f.name = "pc2";
  f.extensions = {"pc2"};
  f.summary = "PC2 point cache, the whole sequence in one file (float32 positions only)";
  f.carries = pointCacheCarries();
  f.fixed_frame_encoder = [](const WriteOptions&) {
    return makePointCacheEncoder(pc2Header, false);
  };
  return f;
}

}  // namespace fcd
