// OBJ out: positions and normals change per frame; texture coordinates, faces and grouping
// statements are formatted once and copied into every frame.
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
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      const Vec3& p = frame.positions[i];
      out += "v ";
      appendVec(out, p);
      if (!rest.colors.empty()) {
        out += ' ';
        appendShortestVec(out, rest.colors[i]);
      }
      out += '\n';
    }
    out += texcoords_;
    for (const Vec3& n : frame.normals) {
      out += "vn ";
      appendVec(out, n);
      out += '\n';
    }
    out += faces_;
  }

 private:
  void appendVec(std::string& out, const Vec3& v) const {
    appendFixed(out, v.x, precision_);
    out += ' ';
    appendFixed(out, v.y, precision_);
    out += ' ';
    appendFixed(out, v.z, precision_);
  }
  static void appendShortestVec(std::string& out, const Vec3& v) {
    appendShortest(out, v.x);
    out += ' ';
    appendShortest(out, v.y);
    out += ' ';
    appendShortest(out, v.z);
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
