#include "io/point_cache_writer.h"

#include "io/byte_order.h"
#include "io/point_cache_file.h"

namespace fcd {

namespace {

class PointCacheWriter final : public SequenceWriter {
 public:
  PointCacheWriter(PointCacheHeader header, bool big_endian)
      : header_(std::move(header)), big_endian_(big_endian) {}

  void begin(const Mesh& rest, const SequenceInfo& info, const std::string& path) override {
    info_ = info;
    points_ = rest.positions.size();
    const std::string header = header_(rest, info);
    header_bytes_ = header.size();
    const std::uint64_t size = header_bytes_ + info.frameCount() * points_ * 12;
    if (info.shared_file.empty())
      file_.create(path, size);
    else
      file_.openShared(info.shared_file, size);
    file_.writeAt(0, header);
  }

  void writeFrame(const FrameView& frame) override {
    buffer_.resize(points_ * 12);
    char* out = buffer_.data();
    for (const Vec3& p : frame.positions) {
      writeF32(out, static_cast<float>(p.x), big_endian_);
      writeF32(out + 4, static_cast<float>(p.y), big_endian_);
      writeF32(out + 8, static_cast<float>(p.z), big_endian_);
      out += 12;
    }
    file_.writeAt(header_bytes_ + info_.indexOf(frame.frame) * points_ * 12, buffer_);
  }

  void finish() override { file_.commit(); }
  std::string_view lastFrameBytes() const override { return buffer_; }
  void abort() override { file_.discard(); }

 private:
  PointCacheHeader header_;
  bool big_endian_;
  SequenceInfo info_;
  std::size_t points_ = 0, header_bytes_ = 0;
  PointCacheFile file_;
  std::string buffer_;
};

}  // namespace

std::unique_ptr<SequenceWriter> makePointCacheWriter(PointCacheHeader header, bool big_endian) {
  return std::make_unique<PointCacheWriter>(std::move(header), big_endian);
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
