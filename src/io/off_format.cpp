#include "io/off_format.h"

#include <charconv>
#include <sstream>

#include "core/error.h"
#include "io/mesh_encoding.h"
#include "io/number_format.h"

namespace fcd {

OpenMeshInput checkOffHeader(const std::string& bytes, const std::string& label) {
  std::istringstream in(bytes);
  std::string line;
  int n = 0;
  const auto bad = [&](const std::string& why) {
    fail(ErrorKind::DataInvalid, label + ":" + std::to_string(n), why);
  };
  // The first line is [ST][C][N][4][n]OFF, optionally followed by BINARY.
  if (!std::getline(in, line)) bad("empty file");
  ++n;
  std::istringstream first(line);
  std::string magic, tail;
  first >> magic;
  std::getline(first >> std::ws, tail);
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0)
    bad("not an OFF file (the first line does not end in OFF)");
  if (magic.find('4') != std::string::npos || magic.find('n') != std::string::npos)
    bad("only 3-dimensional OFF files are supported");
  OpenMeshInput input{".off", tail.rfind("BINARY", 0) == 0, true, std::nullopt, std::nullopt};
  if (input.binary) {
    // Binary OFF: three big-endian int32 counts follow the header line.
    const std::size_t at = static_cast<std::size_t>(in.tellg());
    if (bytes.size() < at + 12) bad("truncated binary OFF header");
    std::size_t v = 0, f = 0;
    for (int k = 0; k < 4; ++k) {
      v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
      f = (f << 8) | static_cast<unsigned char>(bytes[at + 4 + k]);
    }
    if (static_cast<long double>(v) * 12 + static_cast<long double>(f) * 4 > bytes.size() - at - 12)
      bad("truncated binary OFF: the counts need more bytes than the file has");
    input.vertices = v;
    input.faces = f;
    return input;
  }
  // The counts sit on the magic line's remainder or on the next line that is not a comment.
  const auto blank = [](const std::string& s) {
    const std::size_t k = s.find_first_not_of(" \t\r");
    return k == std::string::npos || s[k] == '#';
  };
  std::string counts = tail;
  while (blank(counts)) {
    if (!std::getline(in, counts)) bad("the OFF header has no vertex and face counts");
    ++n;
  }
  std::istringstream c(counts);
  long long v = -1, f = -1;
  c >> v >> f;
  if (!c || v < 0 || f < 0) bad("the OFF counts line needs non-negative vertex and face counts");
  // Each vertex needs at least "x y z" and each face "3 a b c": six characters at the least.
  const long double remaining =
      in.eof() ? 0.0L
               : static_cast<long double>(bytes.size() - static_cast<std::size_t>(in.tellg()));
  if ((static_cast<long double>(v) + static_cast<long double>(f)) * 6 > remaining)
    fail(ErrorKind::DataInvalid, label,
         "truncated OFF: the header declares " + std::to_string(v) + " vertices and " +
             std::to_string(f) + " faces, more than the file holds");
  input.vertices = static_cast<std::size_t>(v);
  input.faces = static_cast<std::size_t>(f);
  return input;
}

namespace {

Mesh readOff(const std::string& bytes, const std::string& label, Diagnostics& diag) {
  return readWithOpenMesh(bytes, checkOffHeader(bytes, label), label, diag);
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
