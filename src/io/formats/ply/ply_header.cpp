#include "io/formats/ply/ply_header.h"

#include <algorithm>
#include <optional>

#include "core/error.h"
#include "io/stream_tokens.h"

namespace fcd {

namespace {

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

}  // namespace

PlyHeader parseHeader(std::string_view bytes, const std::string& label) {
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

void checkBodySize(std::string_view bytes, const PlyHeader& h, const OpenMeshInput& input,
                   const std::string& label) {
  const std::size_t available = bytes.size() - std::min(h.body, bytes.size());
  long double needed = 0;
  for (const PlyElement& e : h.elements) {
    std::uint64_t least = 0;
    for (const PlyProperty& q : e.properties)
      least += input.binary ? (q.list ? q.count_type.size : q.type.size) : 2;
    needed += static_cast<long double>(e.count) * static_cast<long double>(least);
  }
  if (needed > static_cast<long double>(available) || h.body > bytes.size())
    fail(ErrorKind::DataInvalid, label,
         "truncated PLY: the header declares " + std::to_string(*input.vertices) +
             " vertices and " + std::to_string(input.faces.value_or(0)) + " faces, but only " +
             std::to_string(available) + " bytes follow it");
}

}  // namespace fcd
