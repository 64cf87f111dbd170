#include "anim/json_hints.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace fcd {

namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string lowerExtension(const std::string& file) {
  const auto dot = file.rfind('.');
  const auto slash = file.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = file.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool startsWith(std::string_view text, std::string_view word) {
  return text.substr(0, word.size()) == word;
}

// Mesh and point-cache files as their first bytes or their extension show them.
bool looksLikeMesh(std::string_view text, const std::string& file) {
  static constexpr std::array<std::string_view, 8> kExtensions{"obj", "ply", "off", "stl",
                                                               "glb", "drc", "pc2", "mdd"};
  const std::string ext = lowerExtension(file);
  if (std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end()) return true;
  static constexpr std::array<std::string_view, 7> kMagic{"ply",   "OFF",  "solid",      "glTF",
                                                          "DRACO", "COFF", "POINTCACHE2"};
  for (std::string_view magic : kMagic)
    if (startsWith(text, magic)) return true;
  // OBJ: its lines begin with a keyword and a space ("v 1 2 3", "f 1 2 3", "# comment").
  static constexpr std::array<std::string_view, 9> kObj{"v ", "vn ", "vt ",     "f ",     "o ",
                                                        "g ", "# ",  "mtllib ", "usemtl "};
  for (std::string_view word : kObj)
    if (startsWith(text, word)) return true;
  return false;
}

}  // namespace

std::string jsonSyntaxHint(std::string_view text, std::size_t at, const std::string& file) {
  std::size_t first = 0;
  while (first < text.size() && isBlank(text[first])) ++first;
  if (first < text.size() && text[first] != '{' && text[first] != '[') {
    if (looksLikeMesh(text.substr(first), file))
      return "this looks like a mesh: is this the mesh? the description comes first "
             "(fcdeform deform ANIM.json MESH -o OUT)";
    return "this is not a JSON file (a description is a JSON object, starting with '{')";
  }
  if (at >= text.size()) return "";
  const char c = text[at];
  if (c == '/' && at + 1 < text.size() && (text[at + 1] == '/' || text[at + 1] == '*'))
    return "JSON has no comments; remove the " + std::string(text.substr(at, 2)) + " comment";
  if (c == '\'') return "JSON strings take double quotes (\"...\"), not single quotes";
  if (c == ']' || c == '}') {
    std::size_t before = at;
    while (before > 0 && isBlank(text[before - 1])) --before;
    if (before > 0 && text[before - 1] == ',')
      return std::string("a trailing comma before '") + c + "' (JSON allows none; remove it)";
  }
  return "";
}

}  // namespace fcd
