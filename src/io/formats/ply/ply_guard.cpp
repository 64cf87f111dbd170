#include "io/formats/ply/ply_guard.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/formats/ply/ply_header.h"
#include "io/mesh_limits.h"
#include "io/stream_tokens.h"

namespace fcd {

namespace {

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

// A binary body, record by record, copying what OpenMesh gets into |out|. The body must hold
// every element the header declares; bytes after them are reported in |g|'s warnings.
void walkBinaryBody(std::string_view bytes, const PlyHeader& h, const std::string& label,
                    GuardedPly& g) {
  const bool big = h.format == "binary_big_endian";
  const auto at = [&](std::size_t offset) { return label + ": byte " + std::to_string(offset); };
  const std::uint64_t vertices = *g.input.vertices;
  std::string& out = g.bytes;
  std::size_t p = h.body;
  FaceCornerPairs pairs;
  for (const PlyElement& e : h.elements) {
    const bool lists = e.hasLists();
    const std::uint64_t record = e.fixedBytes();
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

GuardedPly guardPlyFile(std::string_view bytes, const std::string& label) {
  PlyHeader h = parseHeader(bytes, label);
  GuardedPly g;
  g.input = {".ply", h.format != "ascii", true, std::nullopt, std::nullopt};
  checkElements(h, label, g.input);
  checkBodySize(bytes, h, g.input, label);
  const std::size_t available = bytes.size() - h.body;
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
