#include "core/error.h"
#include "io/byte_order.h"
#include "io/point_cache_file.h"
#include "io/point_cache_format.h"

namespace fcd {

namespace {

class MddWriter final : public SequenceWriter {
 public:
  void begin(const Mesh& rest, const SequenceInfo& info, const std::string& path) override {
    info_ = info;
    points_ = rest.positions.size();
    const std::size_t frames = info.frameCount();
    std::string header;
    appendI32(header, static_cast<std::int32_t>(frames), true);
    appendI32(header, static_cast<std::int32_t>(points_), true);
    for (std::size_t i = 0; i < frames; ++i)
      appendF32(header,
                static_cast<float>((info.start + static_cast<double>(i) * info.step) / info.fps),
                true);
    header_bytes_ = header.size();
    const std::uint64_t size = header_bytes_ + frames * points_ * 12;
    if (info.shared_file.empty())
      file_.create(path, size);
    else
      file_.openShared(info.shared_file, size);
    file_.writeAt(0, header);
  }

  void writeFrame(const FrameView& frame) override {
    buffer_.clear();
    buffer_.reserve(points_ * 12);
    for (const Vec3& p : frame.positions) {
      appendF32(buffer_, static_cast<float>(p.x), true);
      appendF32(buffer_, static_cast<float>(p.y), true);
      appendF32(buffer_, static_cast<float>(p.z), true);
    }
    file_.writeAt(header_bytes_ + info_.indexOf(frame.frame) * points_ * 12, buffer_);
  }

  void finish() override { file_.commit(); }
  std::string_view lastFrameBytes() const override { return buffer_; }
  void abort() override { file_.discard(); }

 private:
  SequenceInfo info_;
  std::size_t points_ = 0, header_bytes_ = 0;
  PointCacheFile file_;
  std::string buffer_;
};

}  // namespace

FormatDescriptor mddFormat() {
  FormatDescriptor f;
  f.name = "mdd";
  f.extensions = {"mdd"};
  f.summary = "MDD point cache, the whole sequence in one file (big-endian float32 positions)";
  // A point cache plays on the rest mesh loaded beside it, which keeps everything but the
  // positions; only the deformed normals are lost (the host recomputes them).
  f.carries = {.faces = true,
               .texcoords = true,
               .corner_normals = false,
               .vertex_normals = false,
               .shared_vertices = true,
               .groups = true,
               .colors = true};
  f.chunkable = true;
  f.sequence_writer = [](const WriteOptions&) { return std::make_unique<MddWriter>(); };
  return f;
}

}  // namespace fcd
