// Shared by the format tests: a real mesh, a deformed-looking frame of it, and encoding one
// frame with a registered format.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "io/format.h"
#include "io/mesh_input.h"
#include "support/golden.h"

namespace fcd::test {

inline Mesh loadTestMesh(const std::string& name) {
  Diagnostics diag;
  return loadMesh(testdata("meshes/" + name), "", builtinFormats(), diag);
}

// Positions that differ from the rest in every coordinate, so that an axis swap, a vertex
// reordering or a rest-pose write shows.
inline std::vector<Vec3> movedPositions(const Mesh& mesh, double t = 1) {
  std::vector<Vec3> out;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3& p = mesh.positions[i];
    out.push_back({1.5 * p.x + 0.1 * t * std::sin(3.0 * p.y), p.y + 0.25 * t,
                   0.8 * p.z - 0.05 * t * std::cos(2.0 * p.x)});
  }
  return out;
}

// Unit normals, one per slot, that differ from the rest normals.
inline std::vector<Vec3> movedNormals(const Mesh& mesh) {
  std::vector<Vec3> out;
  for (const Vec3& n : mesh.normals) {
    const Vec3 m{n.y, n.z, n.x};
    out.push_back((1 / length(m)) * m);
  }
  return out;
}

inline std::string encodeFrame(const std::string& format, const FormatOptions& options,
                               const Mesh& mesh, const FrameView& frame) {
  const FormatRegistry registry = builtinFormats();
  const FormatDescriptor& f = *registry.byName(format);
  return fcd::encodeFrame(*f.frame_encoder(mesh, f.resolve(options)), frame);
}

inline void writeBytes(const std::string& path, const std::string& bytes) {
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

}  // namespace fcd::test
