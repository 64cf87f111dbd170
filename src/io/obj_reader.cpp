// OBJ through tinyobjloader, checked against an independent scan of the same text.
// tinyobjloader 2.0.0rc10 reports success where it should not (indices past the arrays,
// wrapped huge indices, nan read as 0, a line lost after a byte-order mark), so every number
// and index it returns is compared with what the scan read, with the line it came from.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "io/mesh_limits.h"
#include "io/obj_format.h"

#include <tiny_obj_loader.h>

#include <type_traits>

// The float build reads garbage into doubles: the double build (tinyobjloader_double) is a must.
static_assert(std::is_same_v<tinyobj::real_t, double>, "link tinyobjloader::tinyobjloader_double");

namespace fcd {

namespace {

struct ObjScan {
  std::vector<Corner> corners;                 // resolved, 0-based
  std::vector<std::uint32_t> face_offsets{0};
  std::vector<MeshStatement> statements;
  std::size_t positions = 0, texcoords = 0, normals = 0;
  bool colors = false;
  std::size_t dropped_elements = 0;  // l and p statements
};

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& label) : text_(text), label_(label) {}

  [[noreturn]] void error(const std::string& message) const {
    fail(ErrorKind::DataInvalid, label_ + ":" + std::to_string(line_), message);
  }

  ObjScan run() {
    ObjScan s;
    size_t pos = 0;
    while (pos < text_.size()) {
      size_t end = text_.find('\n', pos);
      if (end == std::string_view::npos) end = text_.size();
      ++line_;
      std::string_view line = text_.substr(pos, end - pos);
      pos = end + 1;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      tokens(line);
      if (tok_.empty() || tok_[0][0] == '#') continue;
      const std::string_view key = tok_[0];
      if (key == "v") {
        if (tok_.size() != 4 && tok_.size() != 7) error("a vertex needs 3 coordinates (or 3 and an RGB colour)");
        numbers(1);
        if (tok_.size() == 7) s.colors = true;
        ++s.positions;
      } else if (key == "vt") {
        if (tok_.size() < 2 || tok_.size() > 4) error("a texture coordinate needs 1 to 3 numbers");
        numbers(1);
        ++s.texcoords;
      } else if (key == "vn") {
        if (tok_.size() != 4) error("a normal needs 3 numbers");
        numbers(1);
        ++s.normals;
      } else if (key == "f") {
        if (tok_.size() < 4) error("a face needs at least 3 corners");
        for (size_t i = 1; i < tok_.size(); ++i) s.corners.push_back(corner(tok_[i], s));
        s.face_offsets.push_back(static_cast<std::uint32_t>(s.corners.size()));
      } else if (key == "o" || key == "g" || key == "s" || key == "usemtl" || key == "mtllib") {
        s.statements.push_back(
            {static_cast<std::uint32_t>(s.face_offsets.size() - 1), std::string(line)});
      } else if (key == "l" || key == "p") {
        ++s.dropped_elements;
      }
      // Other statements (curves, surfaces, vp, ...) carry nothing fcdeform deforms.
    }
    return s;
  }

 private:
  void tokens(std::string_view line) {
    tok_.clear();
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      if (j > i) tok_.push_back(line.substr(i, j - i));
      i = j;
    }
  }

  void numbers(size_t from) {
    for (size_t i = from; i < tok_.size(); ++i) {
      double v = 0;
      const auto t = tok_[i];
      const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
        error("'" + std::string(t) + "' is not a finite number");
    }
  }

  std::int32_t index(std::string_view t, std::size_t count, const char* what) const {
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      error(std::string("bad ") + what + " index '" + std::string(t) + "'");
    // Relative indices count back from the last element read so far.
    const long long resolved = v < 0 ? static_cast<long long>(count) + v : v - 1;
    if (v == 0 || resolved < 0 || resolved >= static_cast<long long>(count))
      error(std::string(what) + " index " + std::string(t) + " is out of range (" +
            std::to_string(count) + " defined so far)");
    return static_cast<std::int32_t>(resolved);
  }

  Corner corner(std::string_view t, const ObjScan& s) const {
    Corner c;
    const size_t a = t.find('/');
    c.v = index(t.substr(0, a), s.positions, "vertex");
    if (a == std::string_view::npos) return c;
    const size_t b = t.find('/', a + 1);
    const auto vt = t.substr(a + 1, b == std::string_view::npos ? std::string_view::npos : b - a - 1);
    if (!vt.empty()) c.vt = index(vt, s.texcoords, "texture coordinate");
    if (b != std::string_view::npos) {
      const auto vn = t.substr(b + 1);
      if (!vn.empty()) c.vn = index(vn, s.normals, "normal");
    }
    return c;
  }

  std::string_view text_;
  const std::string& label_;
  std::size_t line_ = 0;
  std::vector<std::string_view> tok_;
};

// tinyobjloader's peak memory per element, measured on Debian 12 (about 200 bytes per face
// while it parses), plus our own copies; checked before it runs.
void checkObjSize(const ObjScan& s, std::size_t text_bytes, const std::string& label) {
  const std::size_t faces = s.face_offsets.size() - 1;
  checkElementCount(s.positions, 0, 0, "vertices", label);
  checkElementCount(s.corners.size(), 0, 0, "face corners", label);
  checkMemory(2 * std::uint64_t{text_bytes} + 64 * std::uint64_t{s.positions} +
                  48 * std::uint64_t{s.texcoords + s.normals} + 200 * std::uint64_t{faces} +
                  36 * std::uint64_t{s.corners.size()},
              "reading this OBJ file", label);
}

}  // namespace

Mesh readObj(const std::string& bytes, const std::string& label, Diagnostics& diag) {
  // tinyobjloader drops the line after a UTF-8 byte-order mark: strip it first.
  const bool bom = bytes.size() >= 3 && bytes.compare(0, 3, "\xEF\xBB\xBF") == 0;
  const std::string text = bom ? bytes.substr(3) : bytes;
  ObjScan scan = Scanner(text, label).run();
  checkObjSize(scan, text.size(), label);

  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = scan.colors;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config))
    fail(ErrorKind::DataInvalid, label, "tinyobjloader: " + reader.Error());
  const tinyobj::attrib_t& at = reader.GetAttrib();

  auto mismatch = [&](const std::string& what) {
    fail(ErrorKind::DataInvalid, label, "the OBJ reader disagrees with the file about " + what);
  };
  if (at.vertices.size() != 3 * scan.positions) mismatch("the number of vertices");
  if (at.normals.size() != 3 * scan.normals) mismatch("the number of normals");
  if (at.texcoords.size() != 2 * scan.texcoords) mismatch("the number of texture coordinates");

  Mesh mesh;
  mesh.positions.resize(scan.positions);
  for (size_t i = 0; i < scan.positions; ++i)
    mesh.positions[i] = {at.vertices[3 * i], at.vertices[3 * i + 1], at.vertices[3 * i + 2]};
  if (scan.colors && at.colors.size() == 3 * scan.positions) {
    mesh.colors.resize(scan.positions);
    for (size_t i = 0; i < scan.positions; ++i)
      mesh.colors[i] = {at.colors[3 * i], at.colors[3 * i + 1], at.colors[3 * i + 2]};
  }
  mesh.normals.resize(scan.normals);
  for (size_t i = 0; i < scan.normals; ++i)
    mesh.normals[i] = {at.normals[3 * i], at.normals[3 * i + 1], at.normals[3 * i + 2]};
  mesh.texcoords.resize(scan.texcoords);
  for (size_t i = 0; i < scan.texcoords; ++i)
    mesh.texcoords[i] = {at.texcoords[2 * i], at.texcoords[2 * i + 1]};

  // Faces in file order are the shapes' faces in order; each corner must match the scan.
  size_t k = 0, faces = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& m = shape.mesh;
    size_t base = 0;
    for (size_t f = 0; f < m.num_face_vertices.size(); ++f, ++faces) {
      const size_t n = m.num_face_vertices[f];
      if (faces + 1 >= scan.face_offsets.size() ||
          scan.face_offsets[faces + 1] - scan.face_offsets[faces] != n)
        mismatch("face " + std::to_string(faces + 1));
      for (size_t c = 0; c < n; ++c, ++k) {
        const tinyobj::index_t& ix = m.indices[base + c];
        const Corner& want = scan.corners[k];
        if (ix.vertex_index != want.v || ix.texcoord_index != want.vt ||
            ix.normal_index != want.vn)
          mismatch("the indices of face " + std::to_string(faces + 1));
      }
      base += n;
    }
  }
  if (faces != scan.face_offsets.size() - 1) mismatch("the number of faces");
  mesh.corners = std::move(scan.corners);
  mesh.face_offsets = std::move(scan.face_offsets);
  mesh.statements = std::move(scan.statements);
  if (scan.dropped_elements > 0)
    diag.warn(label + ": " + std::to_string(scan.dropped_elements) +
              " line/point elements (l, p) are not deformed and are left out of the output");
  tieNormalsToVertices(mesh);
  checkMesh(mesh, label);
  return mesh;
}

}  // namespace fcd
