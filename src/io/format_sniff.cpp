#include "io/format_sniff.h"

#include <array>
#include <cstdint>

#include "io/byte_order.h"

namespace fcd {

namespace {

bool isLineEnd(char c) {
  return c == '\n' || c == '\r';
}

std::string_view firstLine(std::string_view bytes) {
  const std::size_t end = bytes.find_first_of("\r\n");
  return bytes.substr(0, end);
}

// [ST][C][N][4][n]OFF, then the end of the line or a blank (OFF BINARY, OFF 8 6 0).
bool isOff(std::string_view line) {
  std::size_t p = 0;
  if (line.substr(p, 2) == "ST") p += 2;
  for (const char c : {'C', 'N', '4', 'n'})
    if (line.substr(p, 1) == std::string_view(&c, 1)) ++p;
  if (line.substr(p, 3) != "OFF") return false;
  return p + 3 == line.size() || line[p + 3] == ' ' || line[p + 3] == '\t';
}

bool isBinaryStl(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  const std::uint64_t triangles = readU32(bytes.data() + 80);
  return 84 + 50 * triangles == bytes.size();
}

// The first statement of a text, past blank and '#' lines, is an OBJ keyword.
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

}  // namespace

std::string sniffMeshFormat(std::string_view bytes) {
  const std::string_view line = firstLine(bytes);
  const bool ended = line.size() < bytes.size() && isLineEnd(bytes[line.size()]);
  std::string_view word = line;
  while (!word.empty() && (word.back() == ' ' || word.back() == '\t')) word.remove_suffix(1);
  if ((word == "ply" || word == "PLY") && ended) return "ply";
  if (isOff(line)) return "off";
  if (bytes.substr(0, 4) == "glTF") return "glb";
  if (bytes.substr(0, 5) == "DRACO") return "draco";
  if (bytes.substr(0, 5) == "solid" || isBinaryStl(bytes)) return "stl";
  if (looksLikeObj(bytes)) return "obj";
  return "";
}

}  // namespace fcd
