// OBJ, read by fcdeform's own parser in one pass over the text, in parallel over chunks.
//
// tinyobjloader (2.0.0rc10) was the reader until issue 17 and is still what the tests check
// our reading against. It cannot be made fast enough: on its own it reads the 42 MB test file
// far slower than the 200 MB/s target, single-threaded, and it reports success where it
// should not (indices past the arrays, wrapped huge indices, nan read as 0, a line lost after
// a byte-order mark, an empty index field "1//" read as the next corner's number). So the
// parser here refuses, with file:line, any coordinate that is not finite, any index out of
// range (relative indices count back from the last element read so far) and any malformed
// statement; a colour that is not a finite number (trimesh's nancolor.obj) is white, with a
// warning: colours are not geometry. Empty index fields ("1//", "2/2/") are absent.
//
// The text is cut at line starts into chunks. A first parallel pass counts each chunk's lines,
// elements and face corners; their prefix sums say where every chunk's elements go and how many
// were defined before it, so the mesh is allocated once, at its final size, and the second
// parallel pass parses every chunk straight into it with the same checks a single pass from
// the top would make. Each chunk keeps its first error; the error of the first chunk that has
// one is the file's first error, so the result (mesh or message) does not depend on the chunks
// or on the number of threads. A chunk of a mapped file is read from a copy in the thread's
// buffer (MappedFile::copy): on this kind of virtual machine each page of the mapping costs a
// fault of its own the first time it is read, in both passes (the first gives its pages back).
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string_view>

#include "core/error.h"
#include "core/file_read.h"
#include "core/memory_pages.h"
#include "io/formats/obj/obj.h"
#include "io/formats/obj/obj_parse.h"
#include "io/mesh_limits.h"

namespace fcd {

namespace {

enum class Key { kNone, kV, kVt, kVn, kF, kStatement, kDropped, kOther };

bool blank(char c) {
  return c == ' ' || c == '\t';
}

// The line [pos, end of line) without its '\n' and '\r'; |next| is where the next line starts.
std::string_view lineAt(std::string_view text, std::size_t pos, std::size_t& next) {
  const void* nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
  const std::size_t end =
      nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) : text.size();
  next = end + 1;
  std::string_view line = text.substr(pos, end - pos);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

// What a line's first token says it is, and where that token ends.
Key keyOf(std::string_view line, std::size_t& after) {
  std::size_t i = 0;
  while (i < line.size() && blank(line[i])) ++i;
  std::size_t j = i;
  while (j < line.size() && !blank(line[j])) ++j;
  after = j;
  const std::string_view k = line.substr(i, j - i);
  if (k.empty() || k[0] == '#') return Key::kNone;
  if (k == "v") return Key::kV;
  if (k == "vt") return Key::kVt;
  if (k == "vn") return Key::kVn;
  if (k == "f") return Key::kF;
  if (k == "o" || k == "g" || k == "s" || k == "usemtl" || k == "mtllib") return Key::kStatement;
  if (k == "l" || k == "p") return Key::kDropped;
  return Key::kOther;  // curves, surfaces, vp, ...: nothing fcdeform deforms
}

struct Counts {
  std::size_t lines = 0, positions = 0, texcoords = 0, normals = 0, faces = 0, corners = 0;

  Counts& operator+=(const Counts& o) {
    lines += o.lines;
    positions += o.positions;
    texcoords += o.texcoords;
    normals += o.normals;
    faces += o.faces;
    corners += o.corners;
    return *this;
  }
};

// A chunk's counts, as the parse will find them where every line is well formed (a chunk that
// is not fails, and its error is the file's first).
Counts countChunk(std::string_view text) {
  Counts c;
  std::size_t pos = 0;
  while (pos < text.size()) {
    ++c.lines;
    std::size_t after = 0;
    const std::string_view line = lineAt(text, pos, pos);
    switch (keyOf(line, after)) {
      case Key::kV:
        ++c.positions;
        break;
      case Key::kVt:
        ++c.texcoords;
        break;
      case Key::kVn:
        ++c.normals;
        break;
      case Key::kF:
        ++c.faces;
        for (std::size_t i = after; i < line.size();) {
          while (i < line.size() && blank(line[i])) ++i;
          if (i == line.size()) break;
          ++c.corners;
          while (i < line.size() && !blank(line[i])) ++i;
        }
        break;
      default:
        break;
    }
  }
  return c;
}

double tinyobjValue(std::string_view t);

// Whether |t| is "-"? digits, "." and digits (at least one digit), at most 64 characters: a
// token std::from_chars reads whole as a finite number (no exponent, fewer than 64 integer
// digits), so the common coordinate needs no call to it. Others go to std::from_chars.
bool plainDecimal(std::string_view t) {
  if (t.empty() || t.size() > 64) return false;
  std::size_t i = t[0] == '-' ? 1 : 0, digits = 0;
  for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) ++digits;
  if (i < t.size() && t[i] == '.')
    for (++i; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) ++digits;
  return i == t.size() && digits > 0;
}

// |t| as "-"? and 1 to 18 digits, the value std::from_chars gives it; false for anything else
// (std::from_chars decides those).
bool shortInteger(std::string_view t, long long& v) {
  const std::size_t sign = !t.empty() && t[0] == '-' ? 1 : 0;
  if (t.size() <= sign || t.size() - sign > 18) return false;
  long long m = 0;
  for (std::size_t i = sign; i < t.size(); ++i) {
    if (t[i] < '0' || t[i] > '9') return false;
    m = m * 10 + (t[i] - '0');
  }
  v = sign ? -m : m;
  return true;
}

struct ChunkResult {
  std::vector<std::pair<std::uint32_t, Vec3>> colors;  // (position, colour) of coloured vertices
  std::vector<MeshStatement> statements;
  std::size_t dropped_elements = 0;  // l and p statements
  std::size_t bad_colors = 0;        // vertices whose colour is not finite
  std::size_t first_bad_color_line = 0;
  std::exception_ptr error;  // the chunk's first error
};

// Parses the lines of its text (a chunk) into |mesh|, whose arrays have their final sizes, as a
// single pass would after |before| (the counts of the lines above).
class ChunkParser {
 public:
  ChunkParser(std::string_view text, const std::string& label, Mesh& mesh, const Counts& before)
      : text_(text), label_(label), mesh_(mesh), n_(before) {}

  void run(ChunkResult& r) {
    std::size_t pos = 0;
    while (pos < text_.size()) {
      ++n_.lines;
      const std::string_view line = lineAt(text_, pos, pos);
      std::size_t after = 0;
      const Key key = keyOf(line, after);
      if (key == Key::kNone || key == Key::kOther) continue;
      tokens(line);
      switch (key) {
        case Key::kV:
          vertex(r);
          break;
        case Key::kVt:
          if (tok_.size() < 2 || tok_.size() > 4)
            error("a texture coordinate needs 1 to 3 numbers");
          numbers(1);
          mesh_.texcoords[n_.texcoords++] = {value_[0], tok_.size() > 2 ? value_[1] : 0.0};
          break;
        case Key::kVn:
          if (tok_.size() != 4) error("a normal needs 3 numbers");
          numbers(1);
          mesh_.normals[n_.normals++] = {value_[0], value_[1], value_[2]};
          break;
        case Key::kF:
          if (tok_.size() < 4) error("a face needs at least 3 corners");
          for (size_t i = 1; i < tok_.size(); ++i) mesh_.corners[n_.corners++] = corner(tok_[i]);
          mesh_.face_offsets[++n_.faces] = static_cast<std::uint32_t>(n_.corners);
          break;
        case Key::kStatement:
          r.statements.push_back({static_cast<std::uint32_t>(n_.faces), std::string(line)});
          break;
        case Key::kDropped:
          ++r.dropped_elements;
          break;
        default:
          break;
      }
    }
  }

 private:
  [[noreturn]] void error(const std::string& message) const {
    fail(ErrorKind::DataInvalid, label_ + ":" + std::to_string(n_.lines), message);
  }

  void vertex(ChunkResult& r) {
    if (tok_.size() != 4 && tok_.size() != 5 && tok_.size() != 7)
      error("a vertex needs 3 coordinates (and an optional weight, or an RGB colour)");
    for (size_t i = 1; i < (tok_.size() == 5 ? 5u : 4u); ++i)
      value_[i - 1] = number(i);  // x y z [w]
    if (tok_.size() == 7) {
      const Vec3 c{colorValue(4), colorValue(5), colorValue(6)};
      const bool finite = std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
      if (!finite && r.bad_colors++ == 0) r.first_bad_color_line = n_.lines;
      r.colors.emplace_back(static_cast<std::uint32_t>(n_.positions), finite ? c : Vec3{1, 1, 1});
    }
    mesh_.positions[n_.positions++] = {value_[0], value_[1], value_[2]};
  }

  void tokens(std::string_view line) {
    tok_.clear();
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && blank(line[i])) ++i;
      size_t j = i;
      while (j < line.size() && !blank(line[j])) ++j;
      if (j > i) tok_.push_back(line.substr(i, j - i));
      i = j;
    }
  }

  // A coordinate: std::from_chars decides whether the token is one finite number; the value is
  // tinyobjloader's (see tinyobjValue).
  double number(size_t i) const {
    const auto t = tok_[i];
    if (!plainDecimal(t)) {
      double v = 0;
      const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
        error("'" + std::string(t) + "' is not a finite number");
    }
    return tinyobjValue(t);
  }

  void numbers(size_t from) {
    for (size_t i = from; i < tok_.size(); ++i) value_[i - from] = number(i);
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

  std::int32_t index(std::string_view t, std::size_t count, const char* what) const {
    long long v = 0;
    if (!shortInteger(t, v)) {
      const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size())
        error(std::string("bad ") + what + " index '" + std::string(t) + "'");
    }
    // Relative indices count back from the last element read so far.
    const long long resolved = v < 0 ? static_cast<long long>(count) + v : v - 1;
    if (v == 0 || resolved < 0 || resolved >= static_cast<long long>(count))
      error(std::string(what) + " index " + std::string(t) + " is out of range (" +
            std::to_string(count) + " defined so far)");
    return static_cast<std::int32_t>(resolved);
  }

  Corner corner(std::string_view t) const {
    Corner c;
    const size_t a = t.find('/');
    c.v = index(t.substr(0, a), n_.positions, "vertex");
    if (a == std::string_view::npos) return c;
    const size_t b = t.find('/', a + 1);
    const auto vt =
        t.substr(a + 1, b == std::string_view::npos ? std::string_view::npos : b - a - 1);
    if (!vt.empty()) c.vt = index(vt, n_.texcoords, "texture coordinate");
    if (b != std::string_view::npos) {
      const auto vn = t.substr(b + 1);
      if (!vn.empty()) c.vn = index(vn, n_.normals, "normal");
    }
    return c;
  }

  std::string_view text_;
  const std::string& label_;
  Mesh& mesh_;
  Counts n_;  // so far, in the whole file
  std::vector<std::string_view> tok_;
  std::array<double, 4> value_{};
};

// The value tinyobjloader 2.0.0rc10's tryParseDouble gives a token that std::from_chars read
// as one finite number, computed as it computes it (digits summed times 10^-k, then
// ldexp(m * 5^e, e)). It is not correctly rounded, but every coordinate fcdeform wrote before
// came from it, and version-1 descriptions must give the same bytes as before: where a file's
// values sit half way between two printed digits (spot.obj's, through a rotation that keeps
// them), the last bit decides the printed digit (issue 17 has the numbers).
double tinyobjValue(std::string_view t) {
  const char* c = t.data();
  const char* const end = c + t.size();
  const bool negative = *c == '-';
  if (*c == '-' || *c == '+') ++c;
  double mantissa = 0;
  for (; c != end && *c >= '0' && *c <= '9'; ++c) mantissa = mantissa * 10 + (*c - '0');
  if (c != end && *c == '.') {
    static constexpr double kPow[] = {1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001, 0.0000001};
    int read = 1;
    for (++c; c != end && *c >= '0' && *c <= '9'; ++c, ++read)
      mantissa += (*c - '0') * (read < 8 ? kPow[read] : std::pow(10.0, -read));
  }
  int exponent = 0;
  if (c != end && (*c == 'e' || *c == 'E')) {
    ++c;
    const bool down = c != end && *c == '-';
    if (c != end && (*c == '-' || *c == '+')) ++c;
    for (; c != end && *c >= '0' && *c <= '9'; ++c) {
      if (exponent > 2147483647 / 10) return 0;  // tinyobjloader fails, and keeps its default 0
      exponent = exponent * 10 + (*c - '0');
    }
    if (down) exponent = -exponent;
  }
  return (negative ? -1 : 1) *
         (exponent ? std::ldexp(mantissa * std::pow(5.0, exponent), exponent) : mantissa);
}

// What reading allocates, checked before it does.
void checkObjSize(const Counts& n, const std::string& label) {
  checkElementCount(n.positions, 0, 0, "vertices", label);
  checkElementCount(n.corners, 0, 0, "face corners", label);
  checkMemory(64 * std::uint64_t{n.positions} + 40 * std::uint64_t{n.texcoords + n.normals} +
                  4 * std::uint64_t{n.faces} + 2 * sizeof(Corner) * std::uint64_t{n.corners},
              "reading this OBJ file", label);
}

// Chunks of about |chunk_bytes| that start at line starts.
std::vector<std::size_t> chunkStarts(std::string_view text, std::size_t chunk_bytes) {
  std::vector<std::size_t> starts{0};
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t from =
        std::min(text.size() - 1, pos + std::max<std::size_t>(chunk_bytes, 1) - 1);
    const std::size_t nl = text.find('\n', from);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    starts.push_back(pos);
  }
  if (starts.size() == 1) starts.push_back(0);  // an empty text: one empty chunk
  return starts;
}

// |chunk| itself, or, when it is a piece of a mapped file, a copy in this thread's buffer (valid
// until the thread's next call): the buffer's pages stay mapped from chunk to chunk, while
// each page of the mapping would cost a fault of the virtual machine's the first time it is
// read (MappedBytes). Every pass gets the same bytes.
std::string_view copied(std::string_view chunk, const MappedBytes& mapped) {
  if (!mapped.copy) return chunk;
  thread_local std::string buffer;
  if (buffer.size() < chunk.size()) buffer.resize(std::max(chunk.size(), kObjChunkBytes * 2));
  if (!mapped.copy(chunk, buffer.data())) return chunk;
  return {buffer.data(), chunk.size()};
}

// Room for |n| elements in |v| (untouched), advised to huge pages; its bytes in |pieces|.
template <typename T>
void reserveArray(std::vector<T>& v, std::size_t n,
                  std::vector<std::pair<char*, std::size_t>>& pieces) {
  v.clear();
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  constexpr std::size_t kPiece = std::size_t{1} << 21;
  char* const data = reinterpret_cast<char*>(v.data());
  for (std::size_t at = 0; at < n * sizeof(T); at += kPiece)
    pieces.emplace_back(data + at, std::min(kPiece, n * sizeof(T) - at));
}

// The mesh's arrays at their final sizes. Fresh memory is the dearest part of reading on this
// kind of virtual machine (the kernel clears every page as it is first touched, at about
// 0.5 GB/s here): its pages are mapped on every core first, so that the vectors' own
// initialisation, on one thread, writes memory that is already there.
void sizeArrays(Mesh& mesh, const Counts& total) {
  std::vector<std::pair<char*, std::size_t>> pieces;
  reserveArray(mesh.positions, total.positions, pieces);
  reserveArray(mesh.normals, total.normals, pieces);
  reserveArray(mesh.texcoords, total.texcoords, pieces);
  reserveArray(mesh.corners, total.corners, pieces);
  reserveArray(mesh.face_offsets, total.faces + 1, pieces);
  tbb::parallel_for(std::size_t{0}, pieces.size(),
                    [&](std::size_t i) { populateForWriting(pieces[i].first, pieces[i].second); });
  // The corners (the largest array) are initialised beside the rest.
  tbb::parallel_invoke([&] { mesh.corners.resize(total.corners); },
                       [&] {
                         mesh.positions.resize(total.positions);
                         mesh.normals.resize(total.normals);
                         mesh.texcoords.resize(total.texcoords);
                         mesh.face_offsets.resize(total.faces + 1);
                       });
}

}  // namespace

Mesh parseObj(std::string_view text, const std::string& label, Diagnostics& diag,
              std::size_t chunk_bytes, const MappedBytes& mapped) {
  const std::vector<std::size_t> starts = chunkStarts(text, chunk_bytes);
  const std::size_t chunks = starts.size() - 1;
  std::vector<Counts> before(chunks + 1);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t i) {
    const std::string_view chunk = text.substr(starts[i], starts[i + 1] - starts[i]);
    const std::string_view bytes = copied(chunk, mapped);
    before[i + 1] = countChunk(bytes);
    if (mapped.release) mapped.release(chunk);
  });
  for (std::size_t i = 0; i < chunks; ++i) before[i + 1] += before[i];
  const Counts& total = before[chunks];
  checkObjSize(total, label);

  Mesh mesh;
  sizeArrays(mesh, total);
  std::vector<ChunkResult> results(chunks);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t i) {
    const std::string_view chunk = text.substr(starts[i], starts[i + 1] - starts[i]);
    try {
      const std::string_view bytes = copied(chunk, mapped);
      ChunkParser(bytes, label, mesh, before[i]).run(results[i]);
    } catch (...) {
      results[i].error = std::current_exception();
    }
    if (mapped.release) mapped.release(chunk);
  });
  for (const ChunkResult& r : results)
    if (r.error) std::rethrow_exception(r.error);

  std::size_t bad_colors = 0, first_bad_color_line = 0, dropped = 0, statements = 0;
  bool colored = false;
  for (const ChunkResult& r : results) {
    if (r.bad_colors > 0 && bad_colors == 0) first_bad_color_line = r.first_bad_color_line;
    bad_colors += r.bad_colors;
    dropped += r.dropped_elements;
    statements += r.statements.size();
    colored = colored || !r.colors.empty();
  }
  // Once any vertex has a colour, every vertex has one: white where none is given.
  if (colored) {
    mesh.colors.assign(total.positions, Vec3{1, 1, 1});
    for (const ChunkResult& r : results)
      for (const auto& [v, c] : r.colors) mesh.colors[v] = c;
  }
  mesh.statements.reserve(statements);
  for (ChunkResult& r : results)
    for (MeshStatement& s : r.statements) mesh.statements.push_back(std::move(s));
  if (bad_colors > 0)
    diag.warn(label + ":" + std::to_string(first_bad_color_line) + ": " +
              std::to_string(bad_colors) +
              " vertex colours are not finite numbers; those vertices are white");
  if (dropped > 0)
    diag.warn(label + ": " + std::to_string(dropped) +
              " line/point elements (l, p) are not deformed and are left out of the output");
  tieNormalsToVertices(mesh);
  checkMesh(mesh, label);
  return mesh;
}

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

Mesh readObj(std::string_view bytes, const std::string& label, Diagnostics& diag,
             const MappedBytes& mapped) {
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);  // a UTF-8 byte-order mark
  return parseObj(bytes, label, diag, kObjChunkBytes, mapped);
}

}  // namespace fcd
