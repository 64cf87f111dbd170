// OBJ through tinyobjloader, checked against an independent scan of the same text.
// tinyobjloader 2.0.0rc10 reports success where it should not (indices past the arrays,
// wrapped huge indices, nan read as 0, a line lost after a byte-order mark), so the scan reads
// first and refuses, with the line, any coordinate that is not finite and any index out of
// range; then every count and index tinyobjloader streams through its callbacks must match the
// scan. Its callbacks do not carry vertex colours: those come from the scan, and a colour that
// is not a finite number (trimesh's nancolor.obj) is white, with a warning: colours are not
// geometry. tinyobjloader reads an empty index field ("1//", "2/2/") as the next corner's
// number (atoi skips the blank), so such face lines reach it with the empty fields removed.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <istream>
#include <streambuf>
#include <string_view>

#include "core/error.h"
#include "io/formats/obj/obj.h"
#include "io/mesh_limits.h"

#include <tiny_obj_loader.h>

#include <type_traits>

// The float build reads garbage into doubles: the double build (tinyobjloader_double) is a must.
static_assert(std::is_same_v<tinyobj::real_t, double>, "link tinyobjloader::tinyobjloader_double");

namespace fcd {

namespace {

struct ObjScan {
  std::vector<Corner> corners;  // resolved, 0-based
  std::vector<std::uint32_t> face_offsets{0};
  std::vector<MeshStatement> statements;
  std::size_t positions = 0, texcoords = 0, normals = 0;
  std::vector<Vec3> colors;  // per position once any vertex has one; white where none is given
  std::size_t dropped_elements = 0;  // l and p statements
  std::size_t bad_colors = 0;        // vertices whose colour is not finite
  std::size_t first_bad_color_line = 0;
  // Face lines to give tinyobjloader rewritten: where they are in the text, and what instead.
  struct Edit {
    std::size_t pos, length;
    std::string text;
  };
  std::vector<Edit> face_edits;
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
      const size_t start = pos;
      std::string_view line = text_.substr(pos, end - pos);
      pos = end + 1;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      tokens(line);
      if (tok_.empty() || tok_[0][0] == '#') continue;
      const std::string_view key = tok_[0];
      if (key == "v") {
        if (tok_.size() != 4 && tok_.size() != 5 && tok_.size() != 7)
          error("a vertex needs 3 coordinates (and an optional weight, or an RGB colour)");
        for (size_t i = 1; i < (tok_.size() == 5 ? 5u : 4u); ++i) number(i);  // x y z [w]
        if (tok_.size() == 7) {
          s.colors.resize(s.positions, Vec3{1, 1, 1});
          const Vec3 c{colorValue(4), colorValue(5), colorValue(6)};
          const bool finite = std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
          if (!finite && s.bad_colors++ == 0) s.first_bad_color_line = line_;
          s.colors.push_back(finite ? c : Vec3{1, 1, 1});
        }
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
        bool empty_field = false;
        for (size_t i = 1; i < tok_.size(); ++i) {
          s.corners.push_back(corner(tok_[i], s));
          empty_field = empty_field || tok_[i].back() == '/';
        }
        s.face_offsets.push_back(static_cast<std::uint32_t>(s.corners.size()));
        if (empty_field) s.face_edits.push_back({start, line.size(), withoutEmptyFields()});
      } else if (key == "o" || key == "g" || key == "s" || key == "usemtl" || key == "mtllib") {
        s.statements.push_back(
            {static_cast<std::uint32_t>(s.face_offsets.size() - 1), std::string(line)});
      } else if (key == "l" || key == "p") {
        ++s.dropped_elements;
      }
      // Other statements (curves, surfaces, vp, ...) carry nothing fcdeform deforms.
    }
    if (!s.colors.empty()) s.colors.resize(s.positions, Vec3{1, 1, 1});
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

  double number(size_t i) const {
    double v = 0;
    const auto t = tok_[i];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
      error("'" + std::string(t) + "' is not a finite number");
    return v;
  }

  void numbers(size_t from) const {
    for (size_t i = from; i < tok_.size(); ++i) number(i);
  }

  // A colour component: a number, finite or not ("nan" reads as NaN).
  double colorValue(size_t i) const {
    double v = 0;
    const auto t = tok_[i];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      error("'" + std::string(t) + "' is not a number");
    return v;
  }

  // The current face line with its corners' empty index fields left out: "1//" is "1",
  // "2/2/" is "2/2", "3//4" stays.
  std::string withoutEmptyFields() const {
    std::string out = "f";
    for (size_t i = 1; i < tok_.size(); ++i) {
      const std::string_view t = tok_[i];
      const size_t a = t.find('/');
      const size_t b = a == t.npos ? t.npos : t.find('/', a + 1);
      const std::string_view v = t.substr(0, a);
      const std::string_view vt =
          a == t.npos ? std::string_view() : t.substr(a + 1, b == t.npos ? t.npos : b - a - 1);
      const std::string_view vn = b == t.npos ? std::string_view() : t.substr(b + 1);
      out += ' ';
      out += v;
      if (!vt.empty()) out += "/" + std::string(vt);
      if (!vn.empty()) out += (vt.empty() ? "//" : "/") + std::string(vn);
    }
    return out;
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
    const auto vt =
        t.substr(a + 1, b == std::string_view::npos ? std::string_view::npos : b - a - 1);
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

// What reading needs besides the file: the scan's corners and the mesh (tinyobjloader streams
// through its callbacks and keeps nothing), checked before the values are read.
void checkObjSize(const ObjScan& s, const std::string& label) {
  const std::size_t faces = s.face_offsets.size() - 1;
  checkElementCount(s.positions, 0, 0, "vertices", label);
  checkElementCount(s.corners.size(), 0, 0, "face corners", label);
  checkMemory(64 * std::uint64_t{s.positions} + 40 * std::uint64_t{s.texcoords + s.normals} +
                  4 * std::uint64_t{faces} + 2 * sizeof(Corner) * std::uint64_t{s.corners.size()},
              "reading this OBJ file", label);
}

// An input stream over bytes in memory, so that tinyobjloader reads them without a copy.
class MemoryBuffer : public std::streambuf {
 public:
  explicit MemoryBuffer(std::string_view text) {
    char* p = const_cast<char*>(text.data());  // read only: nothing is ever put back
    setg(p, p, p + text.size());
  }
};

// tinyobjloader's callbacks fill the mesh and compare every face with the scan as it goes.
struct Reading {
  Mesh* mesh;
  const ObjScan* scan;
  std::size_t positions = 0, texcoords = 0, normals = 0, faces = 0, corners = 0;
  std::size_t bad_face = 0;  // 1-based; 0 while every face agrees

  // tinyobjloader passes the file's index (0 for none, negative counting back).
  static bool same(int raw, std::int32_t want, std::size_t count) {
    if (raw == 0) return want == -1;
    const long long resolved = raw < 0 ? static_cast<long long>(count) + raw : raw - 1LL;
    return resolved == want;
  }

  void face(const tinyobj::index_t* ix, int n) {
    ++faces;
    if (bad_face) return;
    const auto& offsets = scan->face_offsets;
    if (faces >= offsets.size() || offsets[faces] - offsets[faces - 1] != std::size_t(n)) {
      bad_face = faces;
      return;
    }
    for (int c = 0; c < n; ++c, ++corners) {
      const Corner& want = scan->corners[corners];
      if (!same(ix[c].vertex_index, want.v, positions) ||
          !same(ix[c].texcoord_index, want.vt, texcoords) ||
          !same(ix[c].normal_index, want.vn, normals)) {
        bad_face = faces;
        return;
      }
    }
  }
};

}  // namespace

bool looksLikeObj(std::string_view bytes) {
  std::size_t pos = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  const std::size_t limit = std::min<std::size_t>(bytes.size(), 1 << 16);
  while (pos < limit) {
    std::size_t end = bytes.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = bytes.size();
    std::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (line.empty() || line.front() == '#') continue;
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 32 && c != '\t') return false;  // not text
    const std::string_view key = line.substr(0, line.find_first_of(" \t"));
    static constexpr std::array<std::string_view, 11> kKeywords = {
        "v", "vt", "vn", "f", "o", "g", "s", "usemtl", "mtllib", "l", "p"};
    for (const std::string_view k : kKeywords)
      if (key == k && line.size() > key.size()) return true;
    return false;
  }
  return false;
}

Mesh readObj(const std::string& bytes, const std::string& label, Diagnostics& diag) {
  // tinyobjloader drops the line after a UTF-8 byte-order mark: skip it first.
  std::string_view text = bytes;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  ObjScan scan = Scanner(text, label).run();
  checkObjSize(scan, label);

  Mesh mesh;
  mesh.positions.resize(scan.positions);
  mesh.normals.resize(scan.normals);
  mesh.texcoords.resize(scan.texcoords);
  Reading reading{&mesh, &scan};
  tinyobj::callback_t cb;
  cb.vertex_cb = [](void* u, double x, double y, double z, double) {
    Reading& r = *static_cast<Reading*>(u);
    if (r.positions < r.mesh->positions.size()) r.mesh->positions[r.positions] = {x, y, z};
    ++r.positions;
  };
  cb.normal_cb = [](void* u, double x, double y, double z) {
    Reading& r = *static_cast<Reading*>(u);
    if (r.normals < r.mesh->normals.size()) r.mesh->normals[r.normals] = {x, y, z};
    ++r.normals;
  };
  cb.texcoord_cb = [](void* u, double x, double y, double) {
    Reading& r = *static_cast<Reading*>(u);
    if (r.texcoords < r.mesh->texcoords.size()) r.mesh->texcoords[r.texcoords] = {x, y};
    ++r.texcoords;
  };
  cb.index_cb = [](void* u, tinyobj::index_t* ix, int n) { static_cast<Reading*>(u)->face(ix, n); };
  // The text with the face lines rewritten where tinyobjloader would misread them.
  std::string edited;
  if (!scan.face_edits.empty()) {
    edited.reserve(text.size());
    std::size_t from = 0;
    for (const ObjScan::Edit& e : scan.face_edits) {
      edited.append(text.substr(from, e.pos - from));
      edited += e.text;
      from = e.pos + e.length;
    }
    edited.append(text.substr(from));
  }
  MemoryBuffer buffer(scan.face_edits.empty() ? text : std::string_view(edited));
  std::istream in(&buffer);
  std::string warn, err;
  // No material reader: a mesh never makes fcdeform open another file.
  if (!tinyobj::LoadObjWithCallback(in, cb, &reading, nullptr, &warn, &err))
    fail(ErrorKind::DataInvalid, label, "tinyobjloader: " + err);

  auto mismatch = [&](const std::string& what) {
    fail(ErrorKind::DataInvalid, label, "the OBJ reader disagrees with the file about " + what);
  };
  if (reading.positions != scan.positions) mismatch("the number of vertices");
  if (reading.normals != scan.normals) mismatch("the number of normals");
  if (reading.texcoords != scan.texcoords) mismatch("the number of texture coordinates");
  if (reading.bad_face) mismatch("face " + std::to_string(reading.bad_face));
  if (reading.faces != scan.face_offsets.size() - 1) mismatch("the number of faces");
  mesh.colors = std::move(scan.colors);
  mesh.corners = std::move(scan.corners);
  mesh.face_offsets = std::move(scan.face_offsets);
  mesh.statements = std::move(scan.statements);
  if (scan.bad_colors > 0)
    diag.warn(label + ":" + std::to_string(scan.first_bad_color_line) + ": " +
              std::to_string(scan.bad_colors) +
              " vertex colours are not finite numbers; those vertices are white");
  if (scan.dropped_elements > 0)
    diag.warn(label + ": " + std::to_string(scan.dropped_elements) +
              " line/point elements (l, p) are not deformed and are left out of the output");
  tieNormalsToVertices(mesh);
  checkMesh(mesh, label);
  return mesh;
}

}  // namespace fcd
