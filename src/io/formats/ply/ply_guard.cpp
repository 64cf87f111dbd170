#include "io/formats/ply/ply_guard.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/error.h"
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

// How OpenMesh 9.0 reads a property's value.
enum class Role {
  kFloat,    // x y z nx ny nz u v s t: read as float, so the type must be float or double
  kColor,    // red green blue alpha (diffuse_*): float if the type is float32, else an integer
  kIndices,  // the face's vertex_indices list
  kOther,    // skipped: a word in ASCII, its size in binary
};

struct PlyProperty {
  std::string name, type_name;
  ScalarType type;  // a scalar's type, a list's entry type
  bool list = false;
  ScalarType count_type;  // a list's count type
  Role role = Role::kOther;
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
  std::size_t body = 0;  // where OpenMesh starts reading the body
  int body_line = 0;     // the line of end_header (ASCII)
};

bool isFloatName(std::string_view n) {
  return n == "x" || n == "y" || n == "z" || n == "nx" || n == "ny" || n == "nz" || n == "u" ||
         n == "v" || n == "s" || n == "t";
}

bool isColorName(std::string_view n, bool vertex) {
  if (n == "red" || n == "green" || n == "blue" || n == "alpha") return true;
  return vertex && (n == "diffuse_red" || n == "diffuse_green" || n == "diffuse_blue");
}

// The header as OpenMesh 9.0's can_u_read reads it: the first line, then one word at a time
// (a "comment" takes the rest of its line; words it does not know are skipped one by one).
PlyHeader parseHeader(const std::string& bytes, const std::string& label) {
  const auto bad = [&](int line, const std::string& why) {
    fail(ErrorKind::DataInvalid, label + ":" + std::to_string(line), why);
  };
  const std::size_t nl = bytes.find('\n');
  std::string_view first = std::string_view(bytes).substr(0, nl);
  while (!first.empty() && isStreamSpace(first.back())) first.remove_suffix(1);
  while (!first.empty() && isStreamSpace(first.front())) first.remove_prefix(1);
  if (first != "ply" && first != "PLY")
    bad(1, "not a PLY file (it does not start with a 'ply' line)");
  if (nl == std::string::npos) bad(1, "the PLY header has no end_header line (truncated file?)");

  PlyHeader h;
  TokenCursor in(bytes, nl + 1, 2);
  const std::string_view keyword = in.next();
  const int format_line = in.line();
  h.format = std::string(in.next());
  const std::string_view version = in.next();
  if (keyword != "format" || in.line() != format_line)
    bad(format_line,
        "the PLY header's second line must be 'format <ascii|binary_little_endian|"
        "binary_big_endian> 1.0'");
  if (h.format != "ascii" && h.format != "binary_little_endian" && h.format != "binary_big_endian")
    bad(format_line, "unknown PLY format " + quoted(h.format));
  if (!streamFloat(version))  // OpenMesh reads it as a float and loops forever if it cannot
    bad(format_line, "the PLY format version must be a number such as 1.0, not " + quoted(version));

  bool comment_last = false;
  std::size_t before = 0;  // where the stream stood before the word just read
  for (;;) {
    before = in.pos();
    const std::string_view word = in.next();
    const int line = in.line();
    if (word.empty()) bad(1, "the PLY header has no end_header line (truncated file?)");
    if (word == "end_header") {
      h.body_line = line;
      break;
    }
    comment_last = word == "comment";
    if (word == "comment") {
      in.skipLine();
    } else if (word == "element") {
      PlyElement e;
      e.name = std::string(in.next());
      const std::string_view count = in.next();
      e.line = line;
      const std::optional<std::uint32_t> n = streamUnsigned(count);
      if (!n || in.line() != line)
        bad(line, "element " + quoted(e.name) + " has no valid count (" + quoted(count) + ")");
      e.count = *n;
      h.elements.push_back(e);
    } else if (word == "property") {
      if (h.elements.empty()) bad(line, "a property before any element");
      PlyProperty p;
      p.line = line;
      const std::string_view kind = in.next();
      if (kind == "list") {
        const std::string_view count_type = in.next(), entry_type = in.next();
        p.name = std::string(in.next());
        p.list = true;
        p.count_type = scalarType(count_type);
        p.type = scalarType(entry_type);
        p.type_name = std::string(entry_type);
        if (!p.count_type.size || !p.type.size || in.line() != line)
          bad(line,
              "unknown list type (a property list needs a count type, an entry type and "
              "a name)");
        if (count_type != "uchar" && count_type != "uint8" && count_type != "uint16" &&
            count_type != "int")
          bad(line, "OpenMesh 9.0 reads list counts of type uchar, uint8, uint16 or int, not " +
                        quoted(count_type));
      } else {
        p.type = scalarType(kind);
        p.type_name = std::string(kind);
        p.name = std::string(in.next());
        if (!p.type.size || in.line() != line) bad(line, "unknown property type " + quoted(kind));
      }
      h.elements.back().properties.push_back(p);
    }
    // Any other word is skipped, as OpenMesh skips it ("obj_info ..." included).
  }
  // The header must be text: OpenMesh reads it as words, and a NUL or a stray binary byte
  // means a damaged or a different file.
  int line = 1;
  for (std::size_t k = 0; k < in.pos(); ++k) {
    const auto c = static_cast<unsigned char>(bytes[k]);
    if (c == '\n') ++line;
    if ((c < 32 && c != '\n' && c != '\r' && c != '\t') || c >= 127)
      bad(line, "the PLY header holds a byte that is not text");
  }
  if (h.format == "ascii") {
    h.body = in.pos();
    return h;
  }
  // OpenMesh starts a binary body 12 bytes (14 after "\r\n") past where the stream stood
  // before it read end_header: right only if end_header is a line of its own right after the
  // previous word's line.
  const std::string_view tail = std::string_view(bytes).substr(before, 14);
  const bool crlf = tail.substr(0, 2) == "\r\n";
  h.body = before + (crlf ? 14 : 12);
  if (tail.substr(0, crlf ? 14 : 12) != (crlf ? "\r\nend_header\r\n" : "\nend_header\n")) {
    if (comment_last)
      bad(h.body_line,
          "a comment is the last line before end_header: OpenMesh 9.0 then reads "
          "the binary data from the wrong byte (move the comment up)");
    bad(h.body_line,
        "end_header must be a line of its own, right after the previous header "
        "line and without trailing blanks: OpenMesh 9.0 finds the binary data by "
        "counting bytes from there");
  }
  return h;
}

// The rules for what OpenMesh 9.0 reads correctly, and the roles of the properties.
void checkElements(PlyHeader& h, const std::string& label, OpenMeshInput& input) {
  const auto bad = [&](int line, const std::string& why) {
    fail(ErrorKind::DataInvalid, label + ":" + std::to_string(line), why);
  };
  bool seen_face = false;
  for (PlyElement& e : h.elements) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    if (vertex && input.vertices) bad(e.line, "more than one vertex element");
    if (face && seen_face) bad(e.line, "more than one face element");
    if (face && !input.vertices) bad(e.line, "the face element comes before the vertex element");
    if (e.count > 0 && e.properties.empty())
      bad(e.line, "element " + quoted(e.name) + " has " + std::to_string(e.count) +
                      " records but no properties");
    int xyz[3] = {0, 0, 0};
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      PlyProperty& p = e.properties[k];
      const std::string what = "property " + quoted(p.name) + " of element " + quoted(e.name);
      if (face && k == 0 && !(p.list && (p.name == "vertex_indices" || p.name == "vertex_index")))
        bad(p.line,
            "the face element must start with a 'vertex_indices' list: OpenMesh 9.0 "
            "drops properties before it and misreads the faces");
      if (p.list && !(face && k == 0) && !seen_face)
        bad(p.line, "list " + what +
                        ": OpenMesh 9.0 reads only the faces' vertex_indices list "
                        "and misreads the records that hold another");
      if (face && k == 0) {
        if (p.type.is_float)
          bad(p.line, "the vertex_indices list must hold integers, not " + quoted(p.type_name));
        p.role = Role::kIndices;
      } else if (vertex && isFloatName(p.name)) {
        if (!p.type.is_float)
          bad(p.line,
              what + " must be float or double for OpenMesh 9.0, not " + quoted(p.type_name));
        p.role = Role::kFloat;
        if (p.name == "x") ++xyz[0];
        if (p.name == "y") ++xyz[1];
        if (p.name == "z") ++xyz[2];
      } else if ((vertex || face) && isColorName(p.name, vertex)) {
        if (p.type.is_float && p.type.size == 8)
          bad(p.line, "colour " + what +
                          " is a double, which OpenMesh 9.0 misreads (use uchar "
                          "or float)");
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
      if (e.properties.empty())
        bad(e.line,
            "the face element must start with a 'vertex_indices' list: OpenMesh 9.0 "
            "drops properties before it and misreads the faces");
      input.faces = e.count;
      seen_face = true;
    }
  }
  if (!input.vertices) bad(1, "the PLY header declares no vertex element");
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

// A binary body, element by element up to the faces (where OpenMesh stops), then the rest for
// its size: the body must end where the file ends.
void checkBinaryBody(const std::string& bytes, const PlyHeader& h, const std::string& label,
                     const OpenMeshInput& input) {
  const bool big = h.format == "binary_big_endian";
  const auto at = [&](std::size_t offset) { return label + ": byte " + std::to_string(offset); };
  const std::uint64_t vertices = *input.vertices;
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
    if (!lists) {  // fixed-size records
      p += static_cast<std::size_t>(e.count * record);
      continue;
    }
    const bool face = e.name == "face";
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const std::size_t start = p;
      for (const PlyProperty& q : e.properties) {
        if (!q.list) {
          if (bytes.size() - p < q.type.size)
            fail(ErrorKind::DataInvalid, at(start),
                 "truncated PLY: the file ends in " + e.name + " " + std::to_string(i) + " of " +
                     std::to_string(e.count));
          p += q.type.size;
          continue;
        }
        if (bytes.size() - p < q.count_type.size)
          fail(ErrorKind::DataInvalid, at(start),
               "truncated PLY: the file ends in " + e.name + " " + std::to_string(i) + " of " +
                   std::to_string(e.count));
        const std::int64_t n = readInteger(&bytes[p], q.count_type, big);
        if (n < 0 ||
            static_cast<std::uint64_t>(n) > (bytes.size() - p - q.count_type.size) / q.type.size)
          fail(ErrorKind::DataInvalid, at(p),
               e.name + " " + std::to_string(i) + " claims a list of " + std::to_string(n) +
                   " entries, more than the rest of the file holds (damaged file?)");
        p += q.count_type.size;
        if (face && q.role == Role::kIndices) {
          pairs.add(static_cast<std::uint64_t>(n), i, start);
          for (std::int64_t k = 0; k < n; ++k, p += q.type.size) {
            const std::int64_t index = readInteger(&bytes[p], q.type, big);
            if (index < 0 || static_cast<std::uint64_t>(index) >= vertices)
              fail(ErrorKind::DataInvalid, at(p),
                   "face " + std::to_string(i) + ": vertex index " + std::to_string(index) +
                       " is out of range (" + std::to_string(vertices) + " vertices)");
          }
        } else {
          p += static_cast<std::size_t>(n) * q.type.size;
        }
      }
    }
  }
  pairs.check(label, false);
  if (p != bytes.size())
    fail(ErrorKind::DataInvalid, at(p),
         std::to_string(bytes.size() - p) +
             " bytes follow the last element the header declares (damaged file?)");
}

// An ASCII body as OpenMesh reads it: one word per property, whatever the lines; coordinates
// and float colours as floats, other colours as ints, list counts and indices as unsigned.
void checkAsciiBody(const std::string& bytes, const PlyHeader& h, const std::string& label,
                    const OpenMeshInput& input) {
  TokenCursor in(bytes, h.body, h.body_line);
  const auto at = [&](int line) { return label + ":" + std::to_string(line); };
  const std::uint64_t vertices = *input.vertices;
  FaceCornerPairs pairs;
  for (const PlyElement& e : h.elements) {
    const bool face = e.name == "face";
    // Each element needs a word per property and a separator: two bytes at the least.
    checkElementCount(e.count, 2 * e.properties.size(), bytes.size() - in.pos() + 1,
                      e.name + " elements", at(in.line()));
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& q : e.properties) {
        const std::string_view t = in.next();
        const auto truncated = [&] {
          fail(ErrorKind::DataInvalid, label,
               "truncated PLY: the header declares " + std::to_string(e.count) + " " + e.name +
                   " elements, the file ends in " + e.name + " " + std::to_string(i));
        };
        if (t.empty()) truncated();
        if (q.role == Role::kFloat || (q.role == Role::kColor && q.color_as_float)) {
          if (!streamFloat(t))
            fail(ErrorKind::DataInvalid, at(in.line()),
                 quoted(t) + " is not a number OpenMesh can read (it reads " + q.name +
                     " as float32)");
        } else if (q.role == Role::kColor) {
          if (!streamInt(t))
            fail(ErrorKind::DataInvalid, at(in.line()),
                 "colour " + q.name + " must be a whole number, not " + quoted(t));
        } else if (q.role == Role::kIndices) {
          const std::optional<std::uint32_t> n = streamUnsigned(t);
          if (!n)
            fail(ErrorKind::DataInvalid, at(in.line()),
                 "face " + std::to_string(i) + " needs a corner count, not " + quoted(t));
          const int line = in.line();
          pairs.add(*n, i, static_cast<std::uint64_t>(line));
          for (std::uint32_t k = 0; k < *n; ++k) {
            const std::string_view v = in.next();
            if (v.empty()) truncated();
            const std::optional<std::uint32_t> index = streamUnsigned(v);
            if (!index)
              fail(ErrorKind::DataInvalid, at(in.line()), "bad vertex index " + quoted(v));
            if (*index >= vertices)
              fail(ErrorKind::DataInvalid, at(in.line()),
                   "vertex index " + std::to_string(*index) + " is out of range (" +
                       std::to_string(vertices) + " vertices)");
          }
        }
        // Other properties are read as words: any word will do.
      }
    }
    if (face) break;  // OpenMesh reads no further
  }
  pairs.check(label, true);
}

}  // namespace

OpenMeshInput guardPlyFile(const std::string& bytes, const std::string& label) {
  PlyHeader h = parseHeader(bytes, label);
  OpenMeshInput input{".ply", h.format != "ascii", true, std::nullopt, std::nullopt};
  checkElements(h, label, input);
  // The smallest body the header allows: each element its binary size (lists empty), or two
  // characters per ASCII word.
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
  if (input.binary)
    checkBinaryBody(bytes, h, label, input);
  else
    checkAsciiBody(bytes, h, label, input);
  return input;
}

}  // namespace fcd
