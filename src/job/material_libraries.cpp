#include "job/material_libraries.h"

#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "fsys/dir.h"

namespace fcd {

namespace {

// A .mtl is a few kilobytes of text; anything past this is not one.
constexpr std::uint64_t kMaxLibraryBytes = std::uint64_t{16} << 20;

// The plain file name |token| names in the mesh's folder, or "" when it names another folder,
// is not a .mtl or is one of the names fcdeform keeps (output_names.h).
std::string plainLibraryName(std::string token) {
  if (token.rfind("./", 0) == 0) token.erase(0, 2);
  const auto ends_mtl = [&] {
    if (token.size() <= 4) return false;
    std::string ext = token.substr(token.size() - 4);
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return ext == ".mtl";
  };
  if (token.find_first_of(std::string("/\\\0", 3)) != std::string::npos || !ends_mtl() ||
      token.find(".tmp-") != std::string::npos)
    return "";
  return token;
}

std::vector<std::string> libraryTokens(const Mesh& mesh) {
  std::vector<std::string> out;
  for (const MeshStatement& s : mesh.statements) {
    std::istringstream words(s.text);
    std::string word;
    if (!(words >> word) || word != "mtllib") continue;
    while (words >> word) out.push_back(word);
  }
  return out;
}

bool sameFile(const std::optional<struct stat>& a, const std::optional<struct stat>& b) {
  return a && b && a->st_dev == b->st_dev && a->st_ino == b->st_ino;
}

}  // namespace

void copyMaterialLibraries(const JobPlan& plan, const DeformOptions& o, Diagnostics& diag) {
  const std::vector<std::string> tokens = libraryTokens(plan.rest);
  if (tokens.empty() || !plan.dir) return;
  const std::string lead = plan.out->name + " output: material library '";
  if (o.mesh_path == "-" || o.mesh_bytes) {
    diag.warn(lead + tokens.front() + "' is not copied: the mesh did not come from a folder");
    return;
  }
  const std::filesystem::path parent = std::filesystem::path(o.mesh_path).parent_path();
  std::unique_ptr<Dir> source;
  for (const std::string& token : tokens) {
    const std::string name = plainLibraryName(token);
    if (name.empty()) {
      diag.warn(lead + token + "' is not copied: only a .mtl beside the mesh is");
      continue;
    }
    try {
      if (!source)
        source = std::make_unique<Dir>(parent.empty() ? "." : parent.string(), Dir::Access::Read);
      if (sameFile(source->stat(name), plan.dir->stat(name))) continue;  // the output is beside
      const std::optional<std::string> bytes = source->read(name, kMaxLibraryBytes);
      if (!bytes) {
        diag.warn(lead + token + "' is not copied: " + source->pathOf(name) +
                  " is missing or not a regular file");
        continue;
      }
      if (const auto there = plan.dir->stat(name); there) {
        if (plan.dir->read(name, kMaxLibraryBytes) == bytes) continue;
        if (!o.overwrite) {
          diag.warn(lead + token + "' is not copied: " + plan.dir->pathOf(name) +
                    " exists with other bytes (use --overwrite)");
          continue;
        }
      }
      writeFileDurably(*plan.dir, name, *bytes);
    } catch (const Error& e) {
      diag.warn(lead + token + "' is not copied: " + e.what());
    }
  }
}

}  // namespace fcd
