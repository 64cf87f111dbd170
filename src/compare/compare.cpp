#include "compare/compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "core/file_read.h"
#include "core/geometry.h"
#include "fsys/path.h"
#include "io/mesh_input.h"
#include "record/journal.h"

namespace fcd {

namespace fs = std::filesystem;

bool CompareReport::within() const {
  if (!missing.empty()) return false;
  for (const FrameComparison& f : frames)
    if (f.over > 0 || !f.topology.empty()) return false;
  return true;
}

const FrameComparison* CompareReport::firstOver() const {
  for (const FrameComparison& f : frames)
    if (f.over > 0) return &f;
  return nullptr;
}

namespace {

// One frame of one side: positions, and the topology where the source has one.
struct Side {
  std::vector<Vec3> positions;
  bool has_faces = false;
  std::vector<std::uint32_t> face_offsets;
  std::vector<std::int32_t> corner_vertices;
};

Side fromMesh(const Mesh& m) {
  Side s;
  s.positions = m.positions;
  s.has_faces = true;
  s.face_offsets = m.face_offsets;
  for (const Corner& c : m.corners) s.corner_vertices.push_back(c.v);
  return s;
}

FrameComparison compareFrames(const std::string& label, const Side& a, const Side& b,
                              const CompareOptions& o) {
  FrameComparison r;
  r.label = label;
  r.vertices = a.positions.size();
  if (a.positions.size() != b.positions.size()) {
    r.topology.push_back("vertex count " + std::to_string(a.positions.size()) + " vs " +
                         std::to_string(b.positions.size()));
    return r;
  }
  if (a.has_faces && b.has_faces) {
    if (a.face_offsets.size() != b.face_offsets.size())
      r.topology.push_back("face count " + std::to_string(a.face_offsets.size() - 1) + " vs " +
                           std::to_string(b.face_offsets.size() - 1));
    else if (a.face_offsets != b.face_offsets || a.corner_vertices != b.corner_vertices) {
      size_t f = 0;
      while (f + 1 < a.face_offsets.size() && a.face_offsets[f + 1] == b.face_offsets[f + 1] &&
             std::equal(a.corner_vertices.begin() + a.face_offsets[f],
                        a.corner_vertices.begin() + a.face_offsets[f + 1],
                        b.corner_vertices.begin() + b.face_offsets[f]))
        ++f;
      r.topology.push_back("face corners differ from face " + std::to_string(f + 1));
    }
  }
  r.tolerance = o.tolerance;
  if (o.relative) {
    const Box box = boundingBox(a.positions);
    r.tolerance = o.tolerance * length(box.max - box.min);
  }
  for (size_t i = 0; i < a.positions.size(); ++i) {
    const double d = length(a.positions[i] - b.positions[i]);
    if (d > r.max_deviation || std::isnan(d)) {
      r.max_deviation = std::isnan(d) ? INFINITY : d;
      r.worst_vertex = i;
    }
    if (!(d <= r.tolerance)) {
      if (r.over == 0) r.first_over = i;
      ++r.over;
    }
  }
  return r;
}

enum class Kind { Mesh, Folder, Manifest, Sequence };

// A sequence file's format (it reads back as frames), or null for a mesh.
const FormatDescriptor* sequenceFormatOf(const std::string& path, const FormatRegistry& registry) {
  const FormatDescriptor* f = registry.forPath(path);
  return f && f->read_sequence ? f : nullptr;
}

Kind kindOf(const std::string& path, const FormatRegistry& registry) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(ErrorKind::InputMissing, path, "no such file or folder");
  if (fs::is_directory(st)) return Kind::Folder;
  if (extensionOf(path) == "json") return Kind::Manifest;
  if (sequenceFormatOf(path, registry)) return Kind::Sequence;
  return Kind::Mesh;
}

FrameSequence readSequence(const std::string& path, const FormatRegistry& registry) {
  return sequenceFormatOf(path, registry)->read_sequence(readFile(path), path);
}

Side readSide(const std::string& path, const CompareOptions& o, const FormatRegistry& registry,
              Diagnostics& diag) {
  return fromMesh(loadMesh(path, o.input_format, registry, diag));
}

// Frame files of a folder: readable mesh files, by name (hidden files and manifests aside).
std::map<std::string, std::string> folderFrames(const std::string& dir,
                                                const FormatRegistry& registry) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.' || !e.is_regular_file()) continue;
    const FormatDescriptor* f = registry.forPath(name);
    if (f && f->canRead()) files[name] = e.path().string();
  }
  return files;
}

// The files a manifest and its journal vouch for, by name.
std::map<std::string, std::string> manifestFrames(const std::string& path) {
  const Manifest m = readJobRecord(path);
  std::map<std::string, std::string> files;
  for (const ManifestEntry& e : m.frames)
    files[e.file] = (fs::path(path).parent_path() / e.file).string();
  if (m.complete)
    files[m.complete->file] = (fs::path(path).parent_path() / m.complete->file).string();
  return files;
}

void compareSequences(const FrameSequence& a, const FrameSequence& b, const CompareOptions& o,
                      CompareReport& report) {
  const size_t n = std::min(a.frames.size(), b.frames.size());
  for (size_t i = 0; i < n; ++i) {
    Side sa, sb;
    sa.positions = a.frames[i];
    sb.positions = b.frames[i];
    report.frames.push_back(compareFrames("sample " + std::to_string(i), sa, sb, o));
  }
  for (size_t i = n; i < a.frames.size(); ++i)
    report.missing.push_back("sample " + std::to_string(i) + " is only in A");
  for (size_t i = n; i < b.frames.size(); ++i)
    report.missing.push_back("sample " + std::to_string(i) + " is only in B");
}

void compareFileSets(const std::map<std::string, std::string>& a,
                     const std::map<std::string, std::string>& b, const CompareOptions& o,
                     const FormatRegistry& registry, Diagnostics& diag, CompareReport& report) {
  for (const auto& [name, path] : a) {
    const auto it = b.find(name);
    if (it == b.end()) {
      report.missing.push_back(name + " is only in A");
      continue;
    }
    if (kindOf(path, registry) == Kind::Sequence) {  // a manifest's point cache
      compareSequences(readSequence(path, registry), readSequence(it->second, registry), o, report);
      continue;
    }
    report.frames.push_back(compareFrames(name, readSide(path, o, registry, diag),
                                          readSide(it->second, o, registry, diag), o));
  }
  for (const auto& [name, path] : b)
    if (!a.count(name)) report.missing.push_back(name + " is only in B");
}

}  // namespace

CompareReport compareInputs(const std::string& a, const std::string& b, const CompareOptions& o,
                            const FormatRegistry& registry, Diagnostics& diag) {
  if (!(o.tolerance >= 0) || !std::isfinite(o.tolerance))
    fail(ErrorKind::Usage, "--tolerance", "must be a finite number >= 0");
  const Kind ka = kindOf(a, registry), kb = kindOf(b, registry);
  if (ka != kb) fail(ErrorKind::Usage, a + " vs " + b, "compare two inputs of the same kind");
  CompareReport report;
  switch (ka) {
    case Kind::Mesh:
      report.kind = "mesh";
      report.frames.push_back(compareFrames(fs::path(a).filename().string(),
                                            readSide(a, o, registry, diag),
                                            readSide(b, o, registry, diag), o));
      break;
    case Kind::Folder:
      report.kind = "folder";
      compareFileSets(folderFrames(a, registry), folderFrames(b, registry), o, registry, diag,
                      report);
      break;
    case Kind::Manifest:
      report.kind = "manifest";
      compareFileSets(manifestFrames(a), manifestFrames(b), o, registry, diag, report);
      break;
    case Kind::Sequence:
      if (sequenceFormatOf(a, registry) != sequenceFormatOf(b, registry))
        fail(ErrorKind::Usage, a + " vs " + b, "compare two sequence files of the same format");
      report.kind = "point cache";
      compareSequences(readSequence(a, registry), readSequence(b, registry), o, report);
      break;
  }
  return report;
}

}  // namespace fcd
