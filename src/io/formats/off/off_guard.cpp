#include "io/formats/off/off_guard.h"

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/mesh_limits.h"
#include "io/stream_tokens.h"

namespace fcd {

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && isStreamSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isStreamSpace(s.back())) s.remove_suffix(1);
  return s;
}

// What OpenMesh 9.0's OFF reader reads from the first line (its can_u_read): [ST][C][N]OFF,
// then, after any one character, BINARY; nothing else on the line counts.
struct OffMagic {
  bool texcoords = false, colors = false, normals = false, binary = false;
};

OffMagic offMagic(std::string_view line, bool has_newline, const std::string& label) {
  const auto bad = [&](const std::string& why) { fail(ErrorKind::DataInvalid, label + ":1", why); };
  OffMagic m;
  std::size_t p = 0;
  if (line.substr(p, 2) == "ST") m.texcoords = true, p += 2;
  if (line.substr(p, 1) == "C") m.colors = true, p += 1;
  if (line.substr(p, 1) == "N") m.normals = true, p += 1;
  if (line.substr(p, 1) == "4" || line.substr(p, 1) == "n")
    bad("only 3-dimensional OFF files are supported");
  if (line.substr(p, 3) != "OFF")
    bad("not an OFF file (the first line must start with [ST][C][N]OFF)");
  // OpenMesh counts the line's '\n' among the characters it may look at for BINARY.
  const std::size_t seen = line.size() + (has_newline ? 1 : 0) - p;
  m.binary = seen >= 10 && line.substr(p + 4, 6) == "BINARY";
  std::string_view rest = line.substr(p + 3);
  if (!rest.empty() && rest[0] != ' ' && rest[0] != '\t' && rest[0] != '\r')
    bad("not an OFF file (the first line must start with [ST][C][N]OFF)");
  if (m.binary) rest = rest.substr(7);
  const std::size_t k = rest.find_first_not_of(" \t\r");
  if (k == std::string_view::npos || rest[k] == '#') return m;
  const char c = rest[k];
  if ((c >= '0' && c <= '9') || c == '-' || c == '+')
    bad("the counts must be on the line after " + std::string(line.substr(0, p + 3)) +
        ": OpenMesh ignores the rest of the first line");
  fail(ErrorKind::DataInvalid, label + ":1",
       "unexpected " + quoted(rest.substr(k, rest.find_first_of(" \t\r", k) - k)) +
           " on the first line (OpenMesh reads only [ST][C][N]OFF and one space and BINARY there)");
}

// OpenMesh 9.0's getColorType: the rest of a COFF vertex or face line, trimmed, counted by its
// single spaces (tabs do not count), less 2 for texture coordinates. It prints "Error in file
// format" to stderr for any count but 0 to 6, so such a line is refused here.
void checkColorRest(std::string_view rest, bool texcoords, const std::string& where) {
  while (!rest.empty() && isStreamSpace(rest.front())) rest.remove_prefix(1);
  while (!rest.empty() && isStreamSpace(rest.back())) rest.remove_suffix(1);
  long count = rest.empty() ? 0 : 1;
  for (const char c : rest) count += c == ' ';
  if (texcoords) count -= 2;
  if (count < 0 || count > 6)
    fail(ErrorKind::DataInvalid, where,
         "OpenMesh 9.0 reads the rest of this line as a colour (3 or 4 values" +
             std::string(texcoords ? ", after 2 texture coordinates" : "") + ") and cannot read " +
             quoted(rest));
}

// ASCII OFF as OpenMesh 9.0 reads it: the counts are the first three numbers after the first
// line (it skips no comments), each vertex is 3 numbers (6 with normals) and then the rest of
// its line, each face a corner count and as many indices (and the rest of its line for COFF).
void checkAsciiOff(const std::string& bytes, std::size_t body, const OffMagic& m,
                   std::string_view magic, const std::string& label, GuardedOff& g) {
  TokenCursor in(bytes, body, 2);
  std::string& out = g.bytes;
  const auto at = [&](int line) { return label + ":" + std::to_string(line); };
  std::uint32_t counts[3] = {};
  int counts_line = 0;
  for (int k = 0; k < 3; ++k) {
    const std::string_view t = in.next();
    if (k == 0) counts_line = in.line();
    if (t.empty())
      fail(ErrorKind::DataInvalid, at(in.line()),
           "the OFF header has no vertex, face and edge counts");
    const std::optional<std::uint32_t> v = streamUnsigned(t);
    if (!v || in.line() != counts_line)
      fail(
          ErrorKind::DataInvalid, at(in.line()),
          "the OFF counts line needs three whole numbers (vertices faces edges), not " + quoted(t));
    counts[k] = *v;
  }
  if (const std::string_view rest = in.restOfLine();
      rest.find_first_not_of(" \t\r") != std::string_view::npos)
    fail(ErrorKind::DataInvalid, at(counts_line),
         "the OFF counts line holds more than three numbers (vertices faces edges)");
  const std::uint64_t vertices = counts[0], faces = counts[1];
  // Each vertex needs at least "\nx y z" after what comes before it, each face "\n3 a b c".
  const std::uint64_t left = bytes.size() - in.pos();
  checkElementCount(vertices, 6, left, "vertices", at(counts_line));
  checkElementCount(faces, 8, left - 6 * vertices, "faces", at(counts_line));

  out.reserve(bytes.size());
  out.append(magic);
  out += "\n" + std::to_string(counts[0]) + " " + std::to_string(counts[1]) + " " +
         std::to_string(counts[2]) + "\n";
  const auto keep = [&](std::string_view t, bool first) {
    if (!first) out += ' ';
    out += t;
  };
  const int per_vertex = m.normals ? 6 : 3;
  for (std::uint64_t i = 0; i < vertices; ++i) {
    for (int k = 0; k < per_vertex; ++k) {
      const std::string_view t = in.next();
      if (t.empty())
        fail(ErrorKind::DataInvalid, label,
             "truncated OFF: the header declares " + std::to_string(vertices) +
                 " vertices, the file ends in vertex " + std::to_string(i));
      if (!streamFloat(t))
        fail(ErrorKind::DataInvalid, at(in.line()),
             quoted(t) + " is not a number OpenMesh can read (it reads OFF as float32)");
      keep(t, k == 0);
    }
    // OpenMesh reads colours and texture coordinates from the rest of the line, and skips it
    // in the other variants.
    const std::string_view rest = trimmed(in.restOfLine());
    if (m.colors) checkColorRest(rest, m.texcoords, at(in.line()));
    if ((m.colors || m.texcoords) && !rest.empty()) keep(rest, false);
    out += '\n';
    in.skipLine();
  }
  FaceCornerPairs pairs;
  for (std::uint64_t f = 0; f < faces; ++f) {
    const std::string_view t = in.next();
    if (t.empty())
      fail(ErrorKind::DataInvalid, label,
           "truncated OFF: the header declares " + std::to_string(faces) +
               " faces, the file ends before face " + std::to_string(f));
    const std::optional<std::uint32_t> corners = streamUnsigned(t);
    if (!corners)
      fail(ErrorKind::DataInvalid, at(in.line()),
           "face " + std::to_string(f) + " needs a corner count, not " + quoted(t));
    const int line = in.line();
    keep(t, true);
    pairs.add(*corners, f, static_cast<std::uint64_t>(line));
    for (std::uint32_t k = 0; k < *corners; ++k) {
      const std::string_view i = in.next();
      if (i.empty())
        fail(ErrorKind::DataInvalid, at(line),
             "truncated OFF: face " + std::to_string(f) + " has " + std::to_string(*corners) +
                 " corners, the file ends after " + std::to_string(k));
      const std::optional<std::uint32_t> index = streamUnsigned(i);
      if (!index) fail(ErrorKind::DataInvalid, at(in.line()), "bad vertex index " + quoted(i));
      if (*index >= vertices)
        fail(ErrorKind::DataInvalid, at(in.line()),
             "vertex index " + std::to_string(*index) + " is out of range (" +
                 std::to_string(vertices) + " vertices)");
      keep(i, false);
    }
    // The rest of the line is the face's colour (any variant may give one): not geometry,
    // and left out.
    if (m.colors) checkColorRest(in.restOfLine(), false, at(in.line()));
    in.skipLine();
    out += '\n';
  }
  pairs.check(label, true);
  g.input.vertices = vertices;
  g.input.faces = faces;
}

// Binary OFF as OpenMesh 9.0 reads it: after the first line, 32-bit counts and records in the
// machine's byte order (little-endian here; the OFF spec says big-endian, which OpenMesh does
// not read): per vertex 3 floats, then 3 for normals, 3 ints for colours, 2 floats for texture
// coordinates; per face a count and as many indices.
void checkBinaryOff(const std::string& bytes, std::size_t body, const OffMagic& m,
                    const std::string& label, OpenMeshInput& input) {
  const auto at = [&](std::size_t offset) { return label + ": byte " + std::to_string(offset); };
  if (bytes.size() < body + 12)
    fail(ErrorKind::DataInvalid, at(body), "truncated binary OFF: no counts after the header");
  const std::uint64_t vertices = readU32(&bytes[body]), faces = readU32(&bytes[body + 4]);
  const std::uint64_t record =
      12 + (m.normals ? 12 : 0) + (m.colors ? 12 : 0) + (m.texcoords ? 8 : 0);
  const std::uint64_t left = bytes.size() - body - 12;
  if (vertices * record + faces * 16 > left) {
    // Say so when the file reads as big-endian: the format's own byte order.
    const std::uint64_t bv = readU32(&bytes[body], true), bf = readU32(&bytes[body + 4], true);
    fail(ErrorKind::DataInvalid, at(body),
         "truncated binary OFF: " + std::to_string(vertices) + " vertices and " +
             std::to_string(faces) + " faces need more than the " + std::to_string(left) +
             " bytes that follow" +
             (bv * record + bf * 16 <= left
                  ? " (read big-endian the counts fit: OpenMesh 9.0 reads binary OFF only "
                    "little-endian, so convert the file to ASCII OFF)"
                  : ""));
  }
  checkElementCount(vertices, record, left, "vertices", at(body));
  std::size_t p = body + 12 + static_cast<std::size_t>(vertices * record);
  FaceCornerPairs pairs;
  for (std::uint64_t f = 0; f < faces; ++f) {
    if (bytes.size() - p < 4)
      fail(ErrorKind::DataInvalid, at(p),
           "truncated binary OFF: the file ends before face " + std::to_string(f) + " of " +
               std::to_string(faces));
    const std::uint64_t corners = readU32(&bytes[p]);
    if (corners > (bytes.size() - p - 4) / 4)
      fail(ErrorKind::DataInvalid, at(p),
           "face " + std::to_string(f) + " claims " + std::to_string(corners) +
               " corners, more than the rest of the file holds");
    pairs.add(corners, f, p);
    p += 4;
    for (std::uint64_t k = 0; k < corners; ++k, p += 4)
      if (const std::uint32_t index = readU32(&bytes[p]); index >= vertices)
        fail(ErrorKind::DataInvalid, at(p),
             "vertex index " + std::to_string(index) + " is out of range (" +
                 std::to_string(vertices) + " vertices)");
  }
  pairs.check(label, false);
  if (p != bytes.size())
    fail(ErrorKind::DataInvalid, at(p),
         std::to_string(bytes.size() - p) + " bytes follow the last face (damaged file?)");
  input.vertices = vertices;
  input.faces = faces;
}

}  // namespace

GuardedOff guardOffFile(const std::string& bytes, const std::string& label) {
  if (bytes.empty()) fail(ErrorKind::DataInvalid, label + ":1", "empty file");
  const std::size_t nl = bytes.find('\n');
  const std::string_view first =
      std::string_view(bytes).substr(0, nl == std::string::npos ? bytes.size() : nl);
  const OffMagic m = offMagic(first, nl != std::string::npos, label);
  if (nl == std::string::npos)
    fail(ErrorKind::DataInvalid, label + ":1",
         "the OFF file ends with its first line: the counts and the mesh are missing");
  GuardedOff g;
  g.input = {".off", m.binary, true, std::nullopt, std::nullopt};
  if (m.binary) {
    checkBinaryOff(bytes, nl + 1, m, label, g.input);
    return g;
  }
  // Comments run from '#' to the end of the line anywhere in the body; blanked (same length,
  // so that the places in messages hold) before the words are read.
  std::string blanked;
  if (bytes.find('#', nl + 1) != std::string::npos) {
    blanked = bytes;
    for (std::size_t k = nl + 1; k < blanked.size(); ++k)
      if (blanked[k] == '#')
        for (; k < blanked.size() && blanked[k] != '\n' && blanked[k] != '\r'; ++k)
          blanked[k] = ' ';
  }
  const std::size_t magic_end = first.find_first_of(" \t\r");
  checkAsciiOff(blanked.empty() ? bytes : blanked, nl + 1, m, first.substr(0, magic_end), label, g);
  return g;
}

}  // namespace fcd
