// OBJ out: positions and normals change per frame; texture coordinates, faces and grouping
// statements are formatted once and copied into every frame.
#include <algorithm>
#include <mutex>

#include "io/number_format.h"
#include "io/obj_format.h"

namespace fcd {

namespace {

class ObjEncoder final : public FrameEncoder {
 public:
  explicit ObjEncoder(const WriteOptions& options) : precision_(options.precision) {}

  void encode(const Mesh& rest, const FrameView& frame, std::string& out) override {
    std::call_once(once_, [&] { formatFixedParts(rest); });
    out.reserve(out.size() + head_.size() + texcoords_.size() + faces_.size() +
                (frame.positions.size() + frame.normals.size()) * (3 * (precision_ + 6) + 4));
    out += "# fcdeform frame ";
    appendInt(out, frame.frame);
    out += '\n';
    out += head_;
    const bool colors = !rest.colors.empty();
    // The changing lines are written straight into the buffer: one bounds check per line.
    const size_t line_max = 4 + 3 * (kFixedMax + 1) + (colors ? 3 * (kShortestMax + 1) : 0);
    LineWriter w(out, line_max);
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      char* p = w.line();
      *p++ = 'v';
      p = writeVec(p, frame.positions[i]);
      if (colors) {
        const Vec3& c = rest.colors[i];
        for (int a = 0; a < 3; ++a) *p++ = ' ', p = writeShortest(p, c[a]);
      }
      *p++ = '\n';
      w.done(p);
    }
    w.finish();
    out += texcoords_;
    LineWriter wn(out, line_max);
    for (const Vec3& n : frame.normals) {
      char* p = wn.line();
      *p++ = 'v';
      *p++ = 'n';
      p = writeVec(p, n);
      *p++ = '\n';
      wn.done(p);
    }
    wn.finish();
    out += faces_;
  }

 private:
  // Appends lines of at most |line_max| bytes to |out| through a raw pointer, growing |out| in
  // large steps, and trims it to what was written in finish().
  class LineWriter {
   public:
    LineWriter(std::string& out, size_t line_max)
        : out_(out), used_(out.size()), line_max_(line_max) {}
    char* line() {
      if (out_.size() - used_ < line_max_)
        out_.resize(std::max(out_.size() * 3 / 2, used_ + (line_max_ << 12)));
      return out_.data() + used_;
    }
    void done(const char* end) { used_ = static_cast<size_t>(end - out_.data()); }
    void finish() { out_.resize(used_); }

   private:
    std::string& out_;
    size_t used_;
    size_t line_max_;
  };

  char* writeVec(char* p, const Vec3& v) const {
    *p++ = ' ';
    p = writeFixed(p, v.x, precision_);
    *p++ = ' ';
    p = writeFixed(p, v.y, precision_);
    *p++ = ' ';
    return writeFixed(p, v.z, precision_);
  }

  void formatFixedParts(const Mesh& rest) {
    size_t s = 0;
    for (; s < rest.statements.size() && rest.statements[s].before_face == 0; ++s)
      head_ += rest.statements[s].text + '\n';
    for (const Vec2& t : rest.texcoords) {
      texcoords_ += "vt ";
      appendShortest(texcoords_, t.x);
      texcoords_ += ' ';
      appendShortest(texcoords_, t.y);
      texcoords_ += '\n';
    }
    for (size_t f = 0; f < rest.faceCount(); ++f) {
      for (; s < rest.statements.size() && rest.statements[s].before_face <= f; ++s)
        faces_ += rest.statements[s].text + '\n';
      faces_ += 'f';
      for (uint32_t k = rest.face_offsets[f]; k < rest.face_offsets[f + 1]; ++k) {
        const Corner& c = rest.corners[k];
        faces_ += ' ';
        appendInt(faces_, c.v + 1);
        if (c.vt >= 0 || c.vn >= 0) faces_ += '/';
        if (c.vt >= 0) appendInt(faces_, c.vt + 1);
        if (c.vn >= 0) {
          faces_ += '/';
          appendInt(faces_, c.vn + 1);
        }
      }
      faces_ += '\n';
    }
    for (; s < rest.statements.size(); ++s) faces_ += rest.statements[s].text + '\n';
  }

  int precision_;
  std::once_flag once_;
  std::string head_, texcoords_, faces_;
};

}  // namespace

FormatDescriptor objFormat() {
  FormatDescriptor f;
  f.name = "obj";
  f.extensions = {"obj"};
  f.summary = "Wavefront OBJ, one file per frame (read: tinyobjloader)";
  f.options = {"--precision N"};
  f.carries = {.faces = true,
               .texcoords = true,
               .corner_normals = true,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = true,
               .colors = true};
  f.read = readObj;
  f.frame_encoder = [](const WriteOptions& o) { return std::make_unique<ObjEncoder>(o); };
  return f;
}

}  // namespace fcd
