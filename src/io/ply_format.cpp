#include "io/ply_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/mesh_encoding.h"
#include "io/number_format.h"

namespace fcd {

namespace {

std::size_t scalarSize(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::size_t min_bytes = 0;  // smallest binary size of one element (lists taken as empty)
  bool has_xyz = false;
};

[[noreturn]] void badPly(const std::string& label, int line, const std::string& why) {
  fail(ErrorKind::DataInvalid, label + ":" + std::to_string(line), why);
}

// The offset of the line after "end_header", which must be a line of its own (OpenMesh 9.0
// reads on forever otherwise), with nothing but text before it.
std::size_t headerEnd(const std::string& bytes, const std::string& label) {
  if (bytes.rfind("ply", 0) != 0) badPly(label, 1, "not a PLY file (it does not start with 'ply')");
  std::size_t end = bytes.find("\nend_header");
  while (end != std::string::npos && bytes.compare(end + 11, 1, "\n") != 0 &&
         bytes.compare(end + 11, 2, "\r\n") != 0)
    end = bytes.find("\nend_header", end + 1);
  if (end == std::string::npos)
    badPly(label, 1, "the PLY header has no end_header line (truncated file?)");
  int line = 1;
  for (std::size_t k = 0; k < end; ++k) {
    const auto c = static_cast<unsigned char>(bytes[k]);
    if (c == '\n') ++line;
    if ((c < 32 && c != '\n' && c != '\r' && c != '\t') || c >= 127)
      badPly(label, line, "the PLY header holds a byte that is not text");
  }
  return bytes.find('\n', end + 1) + 1;
}

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
};

PlyHeader parseHeaderLines(const std::string& text, const std::string& label) {
  std::istringstream header(text);
  PlyHeader h;
  std::string line;
  for (int n = 1; std::getline(header, line); ++n) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      words >> h.format;
      if (h.format != "ascii" && h.format != "binary_little_endian" &&
          h.format != "binary_big_endian")
        badPly(label, n, "unknown PLY format '" + h.format + "'");
    } else if (key == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      const auto r = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (r.ec != std::errc() || r.ptr != count.data() + count.size())
        badPly(label, n, "element '" + e.name + "' has no valid count");
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) badPly(label, n, "a property before any element");
      std::string type, name;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> name;
        if (!scalarSize(count_type) || !scalarSize(item_type))
          badPly(label, n, "unknown list type");
        h.elements.back().min_bytes += scalarSize(count_type);
      } else {
        words >> name;
        if (!scalarSize(type)) badPly(label, n, "unknown property type '" + type + "'");
        h.elements.back().min_bytes += scalarSize(type);
        if (name == "x") h.elements.back().has_xyz = true;
      }
    }
  }
  return h;
}

}  // namespace

OpenMeshInput checkPlyHeader(const std::string& bytes, const std::string& label) {
  const auto bad = [&](int line, const std::string& why) { badPly(label, line, why); };
  const std::size_t body = headerEnd(bytes, label);
  const PlyHeader h = parseHeaderLines(bytes.substr(0, body), label);
  const std::string& format = h.format;
  const std::vector<PlyElement>& elements = h.elements;
  if (format.empty()) bad(2, "the PLY header has no format line");
  OpenMeshInput input{".ply", format != "ascii", true, std::nullopt, std::nullopt};
  // Each element needs at least its binary size, or two characters per ASCII element line.
  const std::size_t available = bytes.size() - body;
  long double needed = 0;
  for (const PlyElement& e : elements) {
    needed += static_cast<long double>(e.count) * (format == "ascii" ? 2.0L : e.min_bytes);
    if (e.name == "vertex") {
      if (!e.has_xyz) bad(1, "the vertex element has no x, y, z");
      input.vertices = e.count;
    }
    if (e.name == "face") input.faces = e.count;
  }
  if (!input.vertices) bad(1, "the PLY header declares no vertex element");
  if (needed > static_cast<long double>(available))
    fail(ErrorKind::DataInvalid, label,
         "truncated PLY: the header declares " + std::to_string(*input.vertices) +
             " vertices and " + std::to_string(input.faces.value_or(0)) + " faces, but only " +
             std::to_string(available) + " bytes follow it");
  return input;
}

namespace {

Mesh readPly(const std::string& bytes, const std::string& label, Diagnostics& diag) {
  return readWithOpenMesh(bytes, checkPlyHeader(bytes, label), label, diag);
}

std::uint8_t colorByte(double c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
}

class PlyEncoder final : public FrameEncoder {
 public:
  explicit PlyEncoder(const WriteOptions& o) : ascii_(o.ascii), precision_(o.precision) {}

  void encode(const Mesh& rest, const FrameView& frame, ByteSink& sink) const override {
    std::string out;
    const std::vector<Vec3> normals = normalsPerVertex(rest, frame.normals);
    const bool colors = !rest.colors.empty();
    std::uint32_t widest = 0;
    for (size_t f = 0; f < rest.faceCount(); ++f)
      widest = std::max(widest, rest.face_offsets[f + 1] - rest.face_offsets[f]);
    out += "ply\nformat ";
    out += ascii_ ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
    out += "comment fcdeform frame " + std::to_string(frame.frame) + "\n";
    out += "element vertex " + std::to_string(frame.positions.size()) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    if (!normals.empty()) out += "property float nx\nproperty float ny\nproperty float nz\n";
    if (colors) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out += "element face " + std::to_string(rest.faceCount()) + "\n";
    out += widest > 255 ? "property list int int vertex_indices\n"
                        : "property list uchar int vertex_indices\n";
    out += "end_header\n";
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      vec(out, frame.positions[i]);
      if (!normals.empty()) vec(out, normals[i]);
      if (colors)
        for (int k = 0; k < 3; ++k) byte(out, colorByte(rest.colors[i][k]));
      if (ascii_) out.back() = '\n';
    }
    for (size_t f = 0; f < rest.faceCount(); ++f) {
      const std::uint32_t k0 = rest.face_offsets[f], k1 = rest.face_offsets[f + 1];
      if (ascii_) {
        appendInt(out, static_cast<int>(k1 - k0));
        for (std::uint32_t k = k0; k < k1; ++k) {
          out += ' ';
          appendInt(out, rest.corners[k].v);
        }
        out += '\n';
      } else {
        if (widest > 255)
          appendU32(out, k1 - k0);
        else
          out += static_cast<char>(k1 - k0);
        for (std::uint32_t k = k0; k < k1; ++k) appendI32(out, rest.corners[k].v);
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

  bool ascii_;
  int precision_;
};

}  // namespace

FormatDescriptor plyFormat() {
  FormatDescriptor f;
  f.name = "ply";
  f.extensions = {"ply"};
  f.summary = "PLY, one file per frame: binary little-endian float32, or ASCII (read: OpenMesh)";
  f.options = {"--ascii", "--precision N (ASCII)"};
  f.carries = {.faces = true,
               .texcoords = false,
               .corner_normals = false,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = false,
               .colors = true};
  f.read = readPly;
  f.frame_encoder = [](const WriteOptions& o) { return std::make_unique<PlyEncoder>(o); };
  return f;
}

}  // namespace fcd
