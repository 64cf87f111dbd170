// OBJ out: positions and normals change per frame; texture coordinates, faces and grouping
// statements are formatted once and copied into every frame.
#include <string>

#include "core/frame_number.h"
#include "io/common_options.h"
#include "io/formats/obj/obj.h"
#include "io/number_format.h"

namespace fcd {

namespace {

class ObjEncoder final : public FrameEncoder {
 public:
  ObjEncoder(const Mesh& rest, const FormatOptions& o)
      : rest_(rest), precision_(o.get("precision")) {
    formatFixedParts();
  }

  void encode(const FrameView& frame, ByteSink& out) const override {
    std::string first = "# fcdeform frame " + frameText(frame.frame) + "\n";
    out.append(first);
    out.append(head_);
    const bool colors = !rest_.colors.empty();
    // The changing lines are written straight into the sink: one bounds check per line.
    const size_t line_max = 4 + 3 * (kFixedMax + 1) + (colors ? 3 * (kShortestMax + 1) : 0);
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      char* p = out.reserve(line_max);
      *p++ = 'v';
      p = writeVec(p, frame.positions[i]);
      if (colors) {
        const Vec3& c = rest_.colors[i];
        for (int a = 0; a < 3; ++a) *p++ = ' ', p = writeShortest(p, c[a]);
      }
      *p++ = '\n';
      out.commit(p);
    }
    out.append(texcoords_);
    for (const Vec3& n : frame.normals) {
      char* p = out.reserve(line_max);
      *p++ = 'v';
      *p++ = 'n';
      p = writeVec(p, n);
      *p++ = '\n';
      out.commit(p);
    }
    out.append(faces_);
  }

 private:
  char* writeVec(char* p, const Vec3& v) const {
    *p++ = ' ';
    p = writeFixed(p, v.x, precision_);
    *p++ = ' ';
    p = writeFixed(p, v.y, precision_);
    *p++ = ' ';
    return writeFixed(p, v.z, precision_);
  }

  // Decimal digits of n (n >= 1).
  static size_t digits(size_t n) {
    size_t d = 1;
    for (; n >= 10; n /= 10) ++d;
    return d;
  }

  void formatFixedParts() {
    // Reserved for the longest each part can be, so that the text is never moved as it grows
    // (tens of MB for a million faces).
    size_t statement_bytes = 0;
    for (const MeshStatement& st : rest_.statements) statement_bytes += st.text.size() + 1;
    texcoords_.reserve(rest_.texcoords.size() * static_cast<size_t>(5 + 2 * kShortestMax));
    const size_t corner_max = 3 + digits(rest_.positions.size() + 1) +
                              digits(rest_.texcoords.size() + 1) + digits(rest_.normals.size() + 1);
    faces_.reserve(2 * rest_.faceCount() + corner_max * rest_.corners.size() + statement_bytes);
    size_t s = 0;
    for (; s < rest_.statements.size() && rest_.statements[s].before_face == 0; ++s)
      head_ += rest_.statements[s].text + '\n';
    for (const Vec2& t : rest_.texcoords) {
      texcoords_ += "vt ";
      appendShortest(texcoords_, t.x);
      texcoords_ += ' ';
      appendShortest(texcoords_, t.y);
      texcoords_ += '\n';
    }
    for (size_t f = 0; f < rest_.faceCount(); ++f) {
      for (; s < rest_.statements.size() && rest_.statements[s].before_face <= f; ++s)
        faces_ += rest_.statements[s].text + '\n';
      faces_ += 'f';
      for (uint32_t k = rest_.face_offsets[f]; k < rest_.face_offsets[f + 1]; ++k) {
        const Corner& c = rest_.corners[k];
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
    for (; s < rest_.statements.size(); ++s) faces_ += rest_.statements[s].text + '\n';
  }

  const Mesh& rest_;
  int precision_;
  std::string head_, texcoords_, faces_;  // the lines every frame repeats
};

}  // namespace

FormatDescriptor objFormat() {
  FormatDescriptor f;
  f.name = "obj";
  f.extensions = {"obj"};
  f.title = "OBJ";
  f.looks_like = looksLikeObj;
  f.looks_like_is_a_guess = true;
  f.summary = "Wavefront OBJ, one file per frame (read: fcdeform, in parallel)";
  f.options = {precisionOption()};
  f.carries = {.faces = true,
               .texcoords = true,
               .corner_normals = true,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = true,
               .colors = true};
  f.read = readObj;
  f.frame_encoder = encoderFor<ObjEncoder>;
  return f;
}

}  // namespace fcd
