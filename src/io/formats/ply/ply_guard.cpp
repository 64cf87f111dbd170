#include "io/formats/ply/ply_guard.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/mesh_limits.h"
#include "io/stream_tokens.h"

namespace fcd {

namespace {

struct ScalarType {
  std::size_t size = 0;  // 0: not a PLY type
  bool is_float = false, is_signed = false;
};

ScalarType scalarType(std::string_view t) {
  if (t == "char" || t == "int8") return {1, false, true};
  if (t == "uchar" || t == "uint8") return {1, false, false};
  if (t == "short" || t == "int16") return {2, false, true};
  if (t == "ushort" || t == "uint16") return {2, false, false};
  if (t == "int" || t == "int32") return {4, false, true};
  if (t == "uint" || t == "uint32") return {4, false, false};
  if (t == "float" || t == "float32") return {4, true, true};
  if (t == "double" || t == "float64") return {8, true, true};
  return {};
}

// How OpenMesh 9.0 reads a property fcdeform keeps.
enum class Role {
  kFloat,    // vertex x y z nx ny nz u v s t: read as float, so the type must be float or double
  kColor,    // vertex red green blue alpha diffuse_*: float if the type is float32, else an int
  kIndices,  // the face's vertex_indices list
  kDropped,  // not given to OpenMesh
};

struct PlyProperty {
  std::string name, type_name;
  ScalarType type;  // a scalar's type, a list's entry type
  bool list = false;
  ScalarType count_type;  // a list's count type
  Role role = Role::kDropped;
  bool color_as_float = false;
  int line = 0;
};

struct PlyElement {
  std::string name;
  std::uint32_t count = 0;
  int line = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // the first byte after the end_header line
  int body_line = 0;     // the line of end_header
};

bool isFloatName(std::string_view n) {
  return n == "x" || n == "y" || n == "z" || n == "nx" || n == "ny" || n == "nz" || n == "u" ||
         n == "v" || n == "s" || n == "t";
}

bool isColorName(std::string_view n) {
  return n == "red" || n == "green" || n == "blue" || n == "alpha" || n == "diffuse_red" ||
         n == "diffuse_green" || n == "diffuse_blue";
}

// The header's lines. Writers end them in LF, CRLF (Windows tools) or a bare CR (Rhino 6), the
// first line tells which: in a bare-CR header a CR is a whole line end, even when the binary
// body right after end_header starts with an LF byte.
class HeaderLines {
 public:
  explicit HeaderLines(std::string_view bytes) : bytes_(bytes) {}

  // The next line without its end; false at the end of the bytes.
  bool next(std::string_view& line) {
    if (pos_ >= bytes_.size()) return false;
    const std::size_t end = bytes_.find_first_of("\r\n", pos_);
    ++number_;
    if (end == std::string_view::npos) {
      line = bytes_.substr(pos_);
      pos_ = bytes_.size();
      return true;
    }
    line = bytes_.substr(pos_, end - pos_);
    if (number_ == 1) bare_cr_ = bytes_[end] == '\r' && bytes_.substr(end, 2) != "\r\n";
    const bool crlf = !bare_cr_ && bytes_.substr(end, 2) == "\r\n";
    pos_ = end + (crlf ? 2 : 1);
    return true;
  }
  int number() const { return number_; }
  std::size_t pos() const { return pos_; }  // just after the last line's end

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  int number_ = 0;
  bool bare_cr_ = false;
};

std::vector<std::string_view> wordsOf(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isStreamSpace(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !isStreamSpace(line[j])) ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

PlyHeader parseHeader(const std::string& bytes, const std::string& label) {
  const auto bad = [&](int line, const std::string& why) {
    fail(ErrorKind::DataInvalid, label + ":" + std::to_string(line), why);
  };
  HeaderLines lines(bytes);
  std::string_view line;
  lines.next(line);
  if (const std::vector<std::string_view> w = wordsOf(line);
      w.size() != 1 || (w[0] != "ply" && w[0] != "PLY"))
    bad(1, "not a PLY file (it does not start with a 'ply' line)");
  const auto noEnd = [&] { bad(1, "the PLY header has no end_header line (truncated file?)"); };
  // The header must be text: a NUL or a stray binary byte means a damaged or a different file.
  const auto text = [&](std::string_view l) {
    for (const char ch : l)
      if (const auto c = static_cast<unsigned char>(ch); (c < 32 && c != '\t') || c >= 127)
        bad(lines.number(), "the PLY header holds a byte that is not text");
  };

  PlyHeader h;
  std::vector<std::string_view> w;
  do {  // the format line, after any blank lines
    if (!lines.next(line)) noEnd();
    w = wordsOf(line);
  } while (w.empty());
  const int format_line = lines.number();
  text(line);
  if (w.size() < 3 || w[0] != "format")
    bad(format_line,
        "the PLY header's second line must be 'format <ascii|binary_little_endian|"
        "binary_big_endian> 1.0'");
  h.format = std::string(w[1]);
  if (h.format != "ascii" && h.format != "binary_little_endian" && h.format != "binary_big_endian")
    bad(format_line, "unknown PLY format " + quoted(h.format));
  if (!streamFloat(w[2]))
    bad(format_line, "the PLY format version must be a number such as 1.0, not " + quoted(w[2]));

  for (;;) {
    if (!lines.next(line)) noEnd();
    const int n = lines.number();
    w = wordsOf(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") {
      text(line);
      continue;
    }
    text(line);
    const std::string_view word = w[0];
    const auto at = [&](std::size_t k) { return k < w.size() ? w[k] : std::string_view(); };
    if (word == "end_header") {
      if (w.size() > 1) bad(n, "end_header must be a line of its own");
      h.body_line = n;
      h.body = lines.pos();
      break;
    }
    if (word == "element") {
      PlyElement e;
      e.name = std::string(at(1));
      e.line = n;
      const std::optional<std::uint32_t> count = streamUnsigned(at(2));
      if (!count || w.size() != 3)
        bad(n, "element " + quoted(e.name) + " has no valid count (" + quoted(at(2)) + ")");
      e.count = *count;
      h.elements.push_back(e);
    } else if (word == "property") {
      if (h.elements.empty()) bad(n, "a property before any element");
      PlyProperty p;
      p.line = n;
      if (at(1) == "list") {
        p.list = true;
        p.count_type = scalarType(at(2));
        p.type = scalarType(at(3));
        p.type_name = std::string(at(3));
        p.name = std::string(at(4));
        if (!p.count_type.size || !p.type.size || w.size() != 5)
          bad(n,
              "unknown list type (a property list needs a count type, an entry type and "
              "a name)");
        if (p.count_type.is_float)
          bad(n, "the count type of list " + quoted(p.name) + " must be an integer type, not " +
                     quoted(at(2)));
      } else {
        p.type = scalarType(at(1));
        p.type_name = std::string(at(1));
        p.name = std::string(at(2));
        if (!p.type.size || w.size() != 3) bad(n, "unknown property type " + quoted(at(1)));
      }
      h.elements.back().properties.push_back(p);
    }
    // Any other line is skipped, as OpenMesh skips words it does not know.
  }
  return h;
}

// Which properties OpenMesh will get, and the rules for reading them right.
void checkElements(PlyHeader& h, const std::string& label, OpenMeshInput& input) {
  const auto bad = [&](int line, const std::string& why) {
    fail(ErrorKind::DataInvalid, label + ":" + std::to_string(line), why);
  };
  for (PlyElement& e : h.elements) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    if (vertex && input.vertices) bad(e.line, "more than one vertex element");
    if (face && input.faces) bad(e.line, "more than one face element");
    if (face && !input.vertices) bad(e.line, "the face element comes before the vertex element");
    if (e.count > 0 && e.properties.empty())
      bad(e.line, "element " + quoted(e.name) + " has " + std::to_string(e.count) +
                      " records but no properties");
    int xyz[3] = {0, 0, 0};
    bool indices = false;
    for (PlyProperty& p : e.properties) {
      const std::string what = "property " + quoted(p.name) + " of element " + quoted(e.name);
      if (face && !indices && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (p.type.is_float)
          bad(p.line, "the vertex_indices list must hold integers, not " + quoted(p.type_name));
        p.role = Role::kIndices;
        indices = true;
      } else if (vertex && !p.list && isFloatName(p.name)) {
        if (!p.type.is_float)
          bad(p.line,
              what + " must be float or double for OpenMesh 9.0, not " + quoted(p.type_name));
        p.role = Role::kFloat;
        if (p.name == "x") ++xyz[0];
        if (p.name == "y") ++xyz[1];
        if (p.name == "z") ++xyz[2];
      } else if (vertex && !p.list && isColorName(p.name)) {
        if (p.type.is_float && p.type.size == 8)
          bad(p.line, "colour " + what +
                          " is a double, which OpenMesh 9.0 misreads (convert it to uchar or "
                          "float, e.g. with MeshLab or trimesh)");
        p.role = Role::kColor;
        p.color_as_float = p.type.is_float;
      }
    }
    if (vertex) {
      if (xyz[0] != 1 || xyz[1] != 1 || xyz[2] != 1)
        bad(e.line, "the vertex element needs the properties x, y and z, once each");
      input.vertices = e.count;
    }
    if (face) {
      if (!indices) bad(e.line, "the face element has no 'vertex_indices' list");
      input.faces = e.count;
    }
  }
  if (!input.vertices) bad(1, "the PLY header declares no vertex element");
}

// The minimal header: the kept vertex properties in file order, then the face indices with an
// int count (every integer count type reads into it).
std::string minimalHeader(const PlyHeader& h) {
  std::string out = "ply\nformat " + h.format + " 1.0\n";
  for (const PlyElement& e : h.elements) {
    if (e.name != "vertex" && e.name != "face") continue;
    out += "element " + e.name + " " + std::to_string(e.count) + "\n";
    for (const PlyProperty& p : e.properties) {
      if (p.role == Role::kIndices) out += "property list int " + p.type_name + " vertex_indices\n";
      if (p.role == Role::kFloat || p.role == Role::kColor)
        out += "property " + p.type_name + " " + p.name + "\n";
    }
  }
  return out + "end_header\n";
}

std::int64_t readInteger(const char* p, const ScalarType& t, bool big_endian) {
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < t.size; ++i) {
    const std::size_t byte = big_endian ? i : t.size - 1 - i;
    u = (u << 8) | static_cast<unsigned char>(p[byte]);
  }
  if (t.is_signed && t.size < 8 && (u >> (8 * t.size - 1)))
    return static_cast<std::int64_t>(u) - (std::int64_t{1} << (8 * t.size));
  return static_cast<std::int64_t>(u);
}

// A binary body, record by record, copying what OpenMesh gets into |out|. The body must hold
// every element the header declares; bytes after them are reported in |g|'s warnings.
void walkBinaryBody(const std::string& bytes, const PlyHeader& h, const std::string& label,
                    GuardedPly& g) {
  const bool big = h.format == "binary_big_endian";
  const auto at = [&](std::size_t offset) { return label + ": byte " + std::to_string(offset); };
  const std::uint64_t vertices = *g.input.vertices;
  std::string& out = g.bytes;
  std::size_t p = h.body;
  FaceCornerPairs pairs;
  for (const PlyElement& e : h.elements) {
    bool lists = false;
    std::uint64_t record = 0;
    for (const PlyProperty& q : e.properties) {
      lists = lists || q.list;
      record += q.list ? q.count_type.size : q.type.size;
    }
    checkElementCount(e.count, record, bytes.size() - p, e.name + " elements", at(p));
    const bool vertex = e.name == "vertex", face = e.name == "face";
    if (!lists && !vertex) {  // fixed-size records nobody reads
      p += static_cast<std::size_t>(e.count * record);
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const std::size_t start = p;
      const auto truncated = [&] {
        fail(ErrorKind::DataInvalid, at(start),
             "truncated PLY: the file ends in " + e.name + " " + std::to_string(i) + " of " +
                 std::to_string(e.count));
      };
      for (const PlyProperty& q : e.properties) {
        if (!q.list) {
          if (bytes.size() - p < q.type.size) truncated();
          if (q.role != Role::kDropped) out.append(bytes, p, q.type.size);
          p += q.type.size;
          continue;
        }
        if (bytes.size() - p < q.count_type.size) truncated();
        const std::int64_t n = readInteger(&bytes[p], q.count_type, big);
        if (n < 0 ||
            static_cast<std::uint64_t>(n) > (bytes.size() - p - q.count_type.size) / q.type.size)
          fail(ErrorKind::DataInvalid, at(p),
               e.name + " " + std::to_string(i) + " claims a list of " + std::to_string(n) +
                   " entries, more than the rest of the file holds (damaged file?)");
        p += q.count_type.size;
        const std::size_t length = static_cast<std::size_t>(n) * q.type.size;
        if (face && q.role == Role::kIndices) {
          pairs.add(static_cast<std::uint64_t>(n), i, start);
          for (std::size_t k = p; k < p + length; k += q.type.size) {
            const std::int64_t index = readInteger(&bytes[k], q.type, big);
            if (index < 0 || static_cast<std::uint64_t>(index) >= vertices)
              fail(ErrorKind::DataInvalid, at(k),
                   "face " + std::to_string(i) + ": vertex index " + std::to_string(index) +
                       " is out of range (" + std::to_string(vertices) + " vertices)");
          }
          appendI32(out, static_cast<std::int32_t>(n), big);
          out.append(bytes, p, length);
        }
        p += length;
      }
    }
  }
  pairs.check(label, false);
  if (p != bytes.size())
    g.warnings.push_back(at(p) + ": " + std::to_string(bytes.size() - p) +
                         " bytes follow the last element the header declares; they are ignored");
}

// An ASCII body as OpenMesh reads it: one word per value, whatever the lines; coordinates and
// float colours as floats, other colours as ints, list counts and indices as unsigned. The kept
// words go to |out| unchanged, a record a line. Reading stops once the vertices and faces are
// read, as OpenMesh stops.
void walkAsciiBody(std::string_view body, const PlyHeader& h, const std::string& label,
                   GuardedPly& g) {
  TokenCursor in(body, 0, h.body_line + 1);
  const auto at = [&](int line) { return label + ":" + std::to_string(line); };
  const std::uint64_t vertices = *g.input.vertices;
  std::string& out = g.bytes;
  FaceCornerPairs pairs;
  bool vertices_read = false, faces_read = !g.input.faces;
  for (const PlyElement& e : h.elements) {
    if (vertices_read && faces_read) break;
    const bool vertex = e.name == "vertex", face = e.name == "face";
    // Each element needs a word per property and a separator: two bytes at the least.
    checkElementCount(e.count, 2 * e.properties.size(), body.size() - in.pos() + 1,
                      e.name + " elements", at(in.line()));
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const auto word = [&] {
        const std::string_view t = in.next();
        if (t.empty())
          fail(ErrorKind::DataInvalid, label,
               "truncated PLY: the header declares " + std::to_string(e.count) + " " + e.name +
                   " elements, the file ends in " + e.name + " " + std::to_string(i));
        return t;
      };
      bool first = true;
      const auto keep = [&](std::string_view t) {
        if (!first) out += ' ';
        out += t;
        first = false;
      };
      for (const PlyProperty& q : e.properties) {
        const std::string_view t = word();
        if (q.list) {
          const std::optional<std::uint32_t> n = streamUnsigned(t);
          if (!n)
            fail(ErrorKind::DataInvalid, at(in.line()),
                 q.role == Role::kIndices
                     ? "face " + std::to_string(i) + " needs a corner count, not " + quoted(t)
                     : e.name + " " + std::to_string(i) + ": list " + quoted(q.name) +
                           " needs an entry count, not " + quoted(t));
          const int line = in.line();
          if (q.role == Role::kIndices) {
            pairs.add(*n, i, static_cast<std::uint64_t>(line));
            keep(t);
          }
          for (std::uint32_t k = 0; k < *n; ++k) {
            const std::string_view v = word();
            if (q.role != Role::kIndices) continue;
            const std::optional<std::uint32_t> index = streamUnsigned(v);
            if (!index)
              fail(ErrorKind::DataInvalid, at(in.line()), "bad vertex index " + quoted(v));
            if (*index >= vertices)
              fail(ErrorKind::DataInvalid, at(in.line()),
                   "vertex index " + std::to_string(*index) + " is out of range (" +
                       std::to_string(vertices) + " vertices)");
            keep(v);
          }
          continue;
        }
        if (q.role == Role::kFloat || (q.role == Role::kColor && q.color_as_float)) {
          if (!streamFloat(t))
            fail(ErrorKind::DataInvalid, at(in.line()),
                 quoted(t) + " is not a number OpenMesh can read (it reads " + q.name +
                     " as float32)");
        } else if (q.role == Role::kColor && !streamInt(t)) {
          fail(ErrorKind::DataInvalid, at(in.line()),
               "colour " + q.name + " must be a whole number, not " + quoted(t));
        }
        if (q.role != Role::kDropped) keep(t);
        // Dropped properties are read as words: any word will do.
      }
      if (vertex || face) out += '\n';
    }
    vertices_read = vertices_read || vertex;
    faces_read = faces_read || face;
  }
  pairs.check(label, true);
}

}  // namespace

GuardedPly guardPlyFile(const std::string& bytes, const std::string& label) {
  PlyHeader h = parseHeader(bytes, label);
  GuardedPly g;
  g.input = {".ply", h.format != "ascii", true, std::nullopt, std::nullopt};
  checkElements(h, label, g.input);
  // The smallest body the header allows: each element its binary size (lists empty), or two
  // characters per ASCII word.
  const std::size_t available = bytes.size() - std::min(h.body, bytes.size());
  long double needed = 0;
  for (const PlyElement& e : h.elements) {
    std::uint64_t least = 0;
    for (const PlyProperty& q : e.properties)
      least += g.input.binary ? (q.list ? q.count_type.size : q.type.size) : 2;
    needed += static_cast<long double>(e.count) * static_cast<long double>(least);
  }
  if (needed > static_cast<long double>(available) || h.body > bytes.size())
    fail(ErrorKind::DataInvalid, label,
         "truncated PLY: the header declares " + std::to_string(*g.input.vertices) +
             " vertices and " + std::to_string(g.input.faces.value_or(0)) + " faces, but only " +
             std::to_string(available) + " bytes follow it");
  g.bytes = minimalHeader(h);
  g.bytes.reserve(g.bytes.size() + available);
  if (g.input.binary) {
    walkBinaryBody(bytes, h, label, g);
    return g;
  }
  // A text body in a bare-CR file: CR ends its lines too (same length, so the places hold).
  std::string_view body = std::string_view(bytes).substr(h.body);
  std::string lf;
  if (body.find('\r') != std::string_view::npos) {
    lf = std::string(body);
    for (std::size_t k = 0; k < lf.size(); ++k)
      if (lf[k] == '\r' && (k + 1 == lf.size() || lf[k + 1] != '\n')) lf[k] = '\n';
    body = lf;
  }
  walkAsciiBody(body, h, label, g);
  return g;
}

}  // namespace fcd
