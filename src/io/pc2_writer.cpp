#include "core/error.h"
#include "io/byte_order.h"
#include "io/point_cache_file.h"
#include "io/point_cache_format.h"

namespace fcd {

namespace {

constexpr std::uint64_t kPc2HeaderBytes = 32;

class Pc2Writer final : public SequenceWriter {
 public:
  void begin(const Mesh& rest, const SequenceInfo& info, const std::string& path) override {
    info_ = info;
    points_ = rest.positions.size();
    std::string header("POINTCACHE2", 12);  // with its terminating zero
    appendI32(header, 1);
    appendI32(header, static_cast<std::int32_t>(points_));
    appendF32(header, static_cast<float>(info.start));
    appendF32(header, static_cast<float>(info.step));
    appendI32(header, static_cast<std::int32_t>(info.frameCount()));
    const std::uint64_t size = kPc2HeaderBytes + info.frameCount() * points_ * 12;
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
      appendF32(buffer_, static_cast<float>(p.x));
      appendF32(buffer_, static_cast<float>(p.y));
      appendF32(buffer_, static_cast<float>(p.z));
    }
    file_.writeAt(kPc2HeaderBytes + info_.indexOf(frame.frame) * points_ * 12, buffer_);
  }

  void finish() override { file_.commit(); }
  std::string_view lastFrameBytes() const override { return buffer_; }
  void abort() override { file_.discard(); }

 private:
  SequenceInfo info_;
  std::size_t points_ = 0;
  PointCacheFile file_;
  std::string buffer_;
};

}  // namespace

FormatDescriptor pc2Format() {
  FormatDescriptor f;
  f.name = "pc2";
  f.extensions = {"pc2"};
  f.summary = "PC2 point cache, the whole sequence in one file (float32 positions only)";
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
  f.sequence_writer = [](const WriteOptions&) { return std::make_unique<Pc2Writer>(); };
  return f;
}

}  // namespace fcd
