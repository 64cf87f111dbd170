#include "io/formats/off/off.h"

#include "core/error.h"
#include "io/common_options.h"
#include "io/formats/off/off_guard.h"
#include "io/mesh_encoding.h"
#include "io/number_format.h"
#include "io/signature.h"

namespace fcd {

namespace {

Mesh readOff(std::string_view view, const std::string& label, Diagnostics& diag,
             const MappedBytes&) {
  const std::string bytes(view);  // the guard and OpenMesh's stream read a string
  const GuardedOff guarded = guardOffFile(bytes, label);
  return readWithOpenMesh(guarded.bytes.empty() ? bytes : guarded.bytes, guarded.input, label,
                          diag);
}

class OffEncoder final : public FrameEncoder {
 public:
  OffEncoder(const Mesh& rest, const FormatOptions& o)
      : rest_(rest), precision_(o.get("precision")) {}

  void encode(const FrameView& frame, ByteSink& sink) const override {
    std::string out;
    const std::vector<Vec3> normals = normalsPerVertex(rest_, frame.normals);
    out += normals.empty() ? "OFF\n" : "NOFF\n";
    appendInt(out, static_cast<long long>(frame.positions.size()));
    out += ' ';
    appendInt(out, static_cast<long long>(rest_.faceCount()));
    out += " 0\n";
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      vec(out, frame.positions[i]);
      if (!normals.empty()) {
        out += ' ';
        vec(out, normals[i]);
      }
      out += '\n';
    }
    for (size_t f = 0; f < rest_.faceCount(); ++f) {
      const std::uint32_t k0 = rest_.face_offsets[f], k1 = rest_.face_offsets[f + 1];
      appendInt(out, k1 - k0);
      for (std::uint32_t k = k0; k < k1; ++k) {
        out += ' ';
        appendInt(out, rest_.corners[k].v);
      }
      out += '\n';
    }
    sink.append(out);
  }

 private:
  void vec(std::string& out, const Vec3& v) const {
    appendFixed(out, v.x, precision_);
    out += ' ';
    appendFixed(out, v.y, precision_);
    out += ' ';
    appendFixed(out, v.z, precision_);
  }
  const Mesh& rest_;
  int precision_;
};

// [ST][C][N][4][n]OFF, then the end of the line or a blank (OFF BINARY, OFF 8 6 0).
bool looksLikeOff(std::string_view bytes) {
  const std::string_view line = firstLine(bytes);
  std::size_t p = 0;
  if (line.substr(p, 2) == "ST") p += 2;
  for (const char c : {'C', 'N', '4', 'n'})
    if (line.substr(p, 1) == std::string_view(&c, 1)) ++p;
  if (line.substr(p, 3) != "OFF") return false;
  return p + 3 == line.size() || line[p + 3] == ' ' || line[p + 3] == '\t';
}

}  // namespace

FormatDescriptor offFormat() {
  FormatDescriptor f;
  f.name = "off";
  f.extensions = {"off"};
  f.title = "OFF";
  f.looks_like = looksLikeOff;
  f.summary = "OFF, one ASCII file per frame; NOFF with vertex normals (read: OpenMesh)";
  f.options = {precisionOption()};
  f.carries = {.faces = true,
               .texcoords = false,
               .corner_normals = false,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = false,
               .colors = false};
  f.reader = readOff;
  f.frame_encoder = encoderFor<OffEncoder>;
  return f;
}

}  // namespace fcd
