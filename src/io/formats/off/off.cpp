#include "io/formats/off/off.h"

#include "core/error.h"
#include "io/mesh_encoding.h"
#include "io/number_format.h"
#include "io/formats/off/off_guard.h"

namespace fcd {

namespace {

Mesh readOff(const std::string& bytes, const std::string& label, Diagnostics& diag) {
  const GuardedOff guarded = guardOffFile(bytes, label);
  return readWithOpenMesh(guarded.bytes.empty() ? bytes : guarded.bytes, guarded.input, label,
                          diag);
}

class OffEncoder final : public FrameEncoder {
 public:
  explicit OffEncoder(const WriteOptions& o) : precision_(o.precision) {}

  void encode(const Mesh& rest, const FrameView& frame, ByteSink& sink) const override {
    std::string out;
    const std::vector<Vec3> normals = normalsPerVertex(rest, frame.normals);
    out += normals.empty() ? "OFF\n" : "NOFF\n";
    appendInt(out, static_cast<long long>(frame.positions.size()));
    out += ' ';
    appendInt(out, static_cast<long long>(rest.faceCount()));
    out += " 0\n";
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      vec(out, frame.positions[i]);
      if (!normals.empty()) {
        out += ' ';
        vec(out, normals[i]);
      }
      out += '\n';
    }
    for (size_t f = 0; f < rest.faceCount(); ++f) {
      const std::uint32_t k0 = rest.face_offsets[f], k1 = rest.face_offsets[f + 1];
      appendInt(out, k1 - k0);
      for (std::uint32_t k = k0; k < k1; ++k) {
        out += ' ';
        appendInt(out, rest.corners[k].v);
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
  int precision_;
};

}  // namespace

FormatDescriptor offFormat() {
  FormatDescriptor f;
  f.name = "off";
  f.extensions = {"off"};
  f.summary = "OFF, one ASCII file per frame; NOFF with vertex normals (read: OpenMesh)";
  f.options = {"--precision N"};
  f.carries = {.faces = true,
               .texcoords = false,
               .corner_normals = false,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = false,
               .colors = false};
  f.read = readOff;
  f.frame_encoder = [](const WriteOptions& o) { return std::make_unique<OffEncoder>(o); };
  return f;
}

}  // namespace fcd
