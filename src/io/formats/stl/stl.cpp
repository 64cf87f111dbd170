#include "io/formats/stl/stl.h"

#include "core/error.h"
#include "core/frame_number.h"
#include "io/byte_order.h"
#include "io/mesh_encoding.h"

namespace fcd {

OpenMeshInput checkStlHeader(const std::string& bytes, const std::string& label) {
  // Binary STL: 80-byte header, uint32 triangle count, 50 bytes per triangle. Some binary
  // files start with "solid" too, so the size decides first.
  if (bytes.size() >= 84) {
    const std::uint32_t triangles = readU32(bytes.data() + 80);
    if (84 + 50 * static_cast<std::uint64_t>(triangles) == bytes.size()) {
      if (triangles == 0) fail(ErrorKind::DataInvalid, label, "the STL file has no triangles");
      return {".stl", true, false, std::nullopt, triangles};
    }
  }
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || bytes.compare(start, 5, "solid") != 0)
    fail(ErrorKind::DataInvalid, label,
         "not an STL file: too short or of the wrong size for binary STL, and no 'solid' "
         "line for ASCII STL");
  if (bytes.find("endsolid", start + 5) == std::string::npos)
    fail(ErrorKind::DataInvalid, label, "truncated ASCII STL: no 'endsolid' line");
  // STL normals are per face, and OpenMesh recomputes them: positions are all it holds.
  return {".stl", false, false, std::nullopt, std::nullopt};
}

namespace {

Mesh readStl(std::string_view view, const std::string& label, Diagnostics& diag,
             const MappedBytes&) {
  const std::string bytes(view);  // the header check and OpenMesh's stream read a string
  Mesh mesh = readWithOpenMesh(bytes, checkStlHeader(bytes, label), label, diag);
  diag.warn(label + ": STL shares no vertices; OpenMesh welded equal corners into " +
            std::to_string(mesh.positions.size()) + " vertices in order of first appearance");
  return mesh;
}

void appendVec(std::string& out, const Vec3& v) {
  appendF32(out, static_cast<float>(v.x));
  appendF32(out, static_cast<float>(v.y));
  appendF32(out, static_cast<float>(v.z));
}

class StlEncoder final : public FrameEncoder {
 public:
  StlEncoder(const Mesh& rest, const FormatOptions&) : triangles_(fanTriangles(rest)) {}

  void encode(const FrameView& frame, ByteSink& sink) const override {
    std::string out;
    std::string header = "fcdeform frame " + frameText(frame.frame);
    header.resize(80, ' ');
    out += header;
    const std::size_t count = triangles_.size() / 3;
    appendU32(out, static_cast<std::uint32_t>(count));
    out.reserve(out.size() + 50 * count);
    for (std::size_t t = 0; t < count; ++t) {
      const Vec3& a = frame.positions[triangles_[3 * t]];
      const Vec3& b = frame.positions[triangles_[3 * t + 1]];
      const Vec3& c = frame.positions[triangles_[3 * t + 2]];
      Vec3 n = cross(b - a, c - a);
      const double len = length(n);
      appendVec(out, len > 0 ? (1 / len) * n : Vec3{});
      appendVec(out, a);
      appendVec(out, b);
      appendVec(out, c);
      out += std::string(2, '\0');  // attribute byte count
    }
    sink.append(out);
  }

 private:
  std::vector<std::uint32_t> triangles_;  // fans of the rest mesh's faces
};

// ASCII STL starts with "solid"; binary STL has no magic word but a size of 84 bytes plus 50
// a triangle.
bool looksLikeStl(std::string_view bytes) {
  if (bytes.substr(0, 5) == "solid") return true;
  if (bytes.size() < 84) return false;
  return 84 + 50 * static_cast<std::uint64_t>(readU32(bytes.data() + 80)) == bytes.size();
}

}  // namespace

FormatDescriptor stlFormat() {
  FormatDescriptor f;
  f.name = "stl";
  f.extensions = {"stl"};
  f.title = "STL";
  f.looks_like = looksLikeStl;
  f.summary = "binary STL, one file per frame, triangles only (read: OpenMesh, welded)";
  f.carries = {.faces = true,
               .texcoords = false,
               .corner_normals = false,
               .vertex_normals = false,
               .shared_vertices = false,
               .groups = false,
               .colors = false};
  f.reader = readStl;
  f.frame_encoder = encoderFor<StlEncoder>;
  return f;
}

}  // namespace fcd
