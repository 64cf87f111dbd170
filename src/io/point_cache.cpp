#include "io/point_cache.h"

#include <span>

#include "core/error.h"
#include "io/byte_order.h"

namespace fcd {

namespace {

class PointCacheEncoder final : public FixedFrameEncoder {
 public:
  PointCacheEncoder(std::size_t points, PointCacheHeader header, bool big_endian)
      : points_(points), header_(std::move(header)), big_endian_(big_endian) {}

  std::string header(const SequenceInfo& info) const override { return header_(points_, info); }

  std::size_t frameBytes() const override { return points_ * 12; }

  void encode(const FrameView& frame, std::string& out) const override {
    out.resize(frame.positions.size() * 12);
    encodeRun(frame.positions, out.data());
  }

  std::size_t runBytesPerPoint() const override { return 12; }

  void encodeRun(std::span<const Vec3> positions, char* out) const override {
    // The byte order is chosen once for the run, so that the loop is a convert and a store.
    if (big_endian_)
      encodeAs<true>(positions, out);
    else
      encodeAs<false>(positions, out);
  }

 private:
  template <bool kBigEndian>
  static void encodeAs(std::span<const Vec3> positions, char* p) {
    for (const Vec3& v : positions) {
      writeF32(p, static_cast<float>(v.x), kBigEndian);
      writeF32(p + 4, static_cast<float>(v.y), kBigEndian);
      writeF32(p + 8, static_cast<float>(v.z), kBigEndian);
      p += 12;
    }
  }

  std::size_t points_;
  PointCacheHeader header_;
  bool big_endian_;
};

}  // namespace

std::unique_ptr<FixedFrameEncoder> makePointCacheEncoder(const Mesh& rest, PointCacheHeader header,
                                                         bool big_endian) {
  return std::make_unique<PointCacheEncoder>(rest.positions.size(), std::move(header), big_endian);
}

std::vector<std::vector<Vec3>> readPointCacheFrames(const std::string& bytes, std::size_t at,
                                                    std::size_t frames, std::size_t points,
                                                    bool big_endian) {
  std::vector<std::vector<Vec3>> out(frames, std::vector<Vec3>(points));
  for (auto& frame : out)
    for (Vec3& p : frame) {
      const char* b = bytes.data() + at;
      p = {readF32(b, big_endian), readF32(b + 4, big_endian), readF32(b + 8, big_endian)};
      at += 12;
    }
  return out;
}

void requirePointCacheSize(const std::string& bytes, std::uint64_t need, const std::string& label) {
  if (bytes.size() != need)
    fail(ErrorKind::DataInvalid, label,
         "point cache is " + std::to_string(bytes.size()) + " bytes, its header says " +
             std::to_string(need));
}

FormatCarries pointCacheCarries() {
  return {.faces = true,
          .texcoords = true,
          .corner_normals = false,
          .vertex_normals = false,
          .shared_vertices = true,
          .groups = true,
          .colors = true};
}

}  // namespace fcd
