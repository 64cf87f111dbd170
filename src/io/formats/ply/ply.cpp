#include "io/formats/ply/ply.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "core/error.h"
#include "core/frame_number.h"
#include "io/byte_order.h"
#include "io/common_options.h"
#include "io/formats/ply/ply_direct.h"
#include "io/formats/ply/ply_guard.h"
#include "io/formats/ply/ply_header.h"
#include "io/mesh_encoding.h"
#include "io/number_format.h"
#include "io/signature.h"

namespace fcd {

namespace {

std::uint8_t colorByte(double c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
}

class PlyEncoder final : public FrameEncoder {
 public:
  PlyEncoder(const Mesh& rest, const FormatOptions& o)
      : rest_(rest), ascii_(o.get("ascii") != 0), precision_(o.get("precision")) {}

  void encode(const FrameView& frame, ByteSink& sink) const override {
    std::string out;
    const std::vector<Vec3> normals = normalsPerVertex(rest_, frame.normals);
    const bool colors = !rest_.colors.empty();
    std::uint32_t widest = 0;
    for (size_t f = 0; f < rest_.faceCount(); ++f)
      widest = std::max(widest, rest_.face_offsets[f + 1] - rest_.face_offsets[f]);
    out += "ply\nformat ";
    out += ascii_ ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
    out += "comment fcdeform frame " + frameText(frame.frame) + "\n";
    out += "element vertex " + std::to_string(frame.positions.size()) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    if (!normals.empty()) out += "property float nx\nproperty float ny\nproperty float nz\n";
    if (colors) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out += "element face " + std::to_string(rest_.faceCount()) + "\n";
    out += widest > 255 ? "property list int int vertex_indices\n"
                        : "property list uchar int vertex_indices\n";
    out += "end_header\n";
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      vec(out, frame.positions[i]);
      if (!normals.empty()) vec(out, normals[i]);
      if (colors)
        for (int k = 0; k < 3; ++k) byte(out, colorByte(rest_.colors[i][k]));
      if (ascii_) out.back() = '\n';
    }
    for (size_t f = 0; f < rest_.faceCount(); ++f) {
      const std::uint32_t k0 = rest_.face_offsets[f], k1 = rest_.face_offsets[f + 1];
      if (ascii_) {
        appendInt(out, static_cast<int>(k1 - k0));
        for (std::uint32_t k = k0; k < k1; ++k) {
          out += ' ';
          appendInt(out, rest_.corners[k].v);
        }
        out += '\n';
      } else {
        if (widest > 255)
          appendU32(out, k1 - k0);
        else
          out += static_cast<char>(k1 - k0);
        for (std::uint32_t k = k0; k < k1; ++k) appendI32(out, rest_.corners[k].v);
      }
    }
    sink.append(out);
  }

 private:
  void vec(std::string& out, const Vec3& v) const {
    for (int k = 0; k < 3; ++k) {
      if (ascii_) {
        appendFixed(out, v[k], precision_);
        out += ' ';
      } else {
        appendF32(out, static_cast<float>(v[k]));
      }
    }
  }
  void byte(std::string& out, std::uint8_t b) const {
    if (ascii_) {
      appendInt(out, b);
      out += ' ';
    } else {
      out += static_cast<char>(b);
    }
  }

  const Mesh& rest_;
  bool ascii_;
  int precision_;
};

// "ply" alone on the first line.
bool looksLikePly(std::string_view bytes) {
  std::string_view word = firstLine(bytes);
  while (!word.empty() && (word.back() == ' ' || word.back() == '\t')) word.remove_suffix(1);
  return (word == "ply" || word == "PLY") && firstLineEnds(bytes);
}

}  // namespace

Mesh readPly(std::string_view bytes, const std::string& label, Diagnostics& diag,
             const MappedBytes&) {
  PlyHeader h = parseHeader(bytes, label);
  OpenMeshInput input{".ply", h.format != "ascii", true, std::nullopt, std::nullopt};
  checkElements(h, label, input);
  checkBodySize(bytes, h, input, label);
  if (input.binary) {
    std::vector<std::string> warnings;
    if (std::optional<Mesh> mesh = readBinaryPlyDirect(bytes, h, input, label, warnings)) {
      for (const std::string& w : warnings) diag.warn(w);
      return std::move(*mesh);
    }
  }
  // ASCII, and what the direct reader leaves: the guard, then OpenMesh.
  return readPlyThroughOpenMesh(bytes, label, diag);
}

Mesh readPlyThroughOpenMesh(std::string_view bytes, const std::string& label, Diagnostics& diag) {
  const GuardedPly guarded = guardPlyFile(bytes, label);
  for (const std::string& w : guarded.warnings) diag.warn(w);
  return readWithOpenMesh(guarded.bytes, guarded.input, label, diag);
}

FormatDescriptor plyFormat() {
  FormatDescriptor f;
  f.name = "ply";
  f.extensions = {"ply"};
  f.title = "PLY";
  f.looks_like = looksLikePly;
  f.summary = "PLY, one file per frame: binary little-endian float32, or ASCII (read: OpenMesh)";
  f.options = {
      {.name = "ascii", .is_switch = true, .help = "Write ASCII instead of binary little-endian"},
      precisionOption()};
  f.carries = {.faces = true,
               .texcoords = false,
               .corner_normals = false,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = false,
               .colors = true};
  f.reader = readPly;
  f.frame_encoder = encoderFor<PlyEncoder>;
  return f;
}

}  // namespace fcd
