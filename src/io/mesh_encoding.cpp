#include "io/mesh_encoding.h"

#include <cmath>

namespace fcd {

std::vector<std::uint32_t> fanTriangles(const Mesh& mesh) {
  std::vector<std::uint32_t> tris;
  tris.reserve(3 * (mesh.corners.size() - 2 * mesh.faceCount()));
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const uint32_t first = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
    for (uint32_t k = first + 1; k + 1 < end; ++k) {
      tris.push_back(static_cast<uint32_t>(mesh.corners[first].v));
      tris.push_back(static_cast<uint32_t>(mesh.corners[k].v));
      tris.push_back(static_cast<uint32_t>(mesh.corners[k + 1].v));
    }
  }
  return tris;
}

bool hasVertexNormalSlots(const Mesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size()) return false;
  for (size_t k = 0; k < mesh.normal_vertex.size(); ++k)
    if (mesh.normal_vertex[k] != static_cast<int32_t>(k)) return false;
  return true;
}

bool normalsDifferAtAVertex(const Mesh& mesh) {
  // Directions closer than this agree: normals read from text files carry about six digits.
  constexpr double kSame = 1e-6;
  std::vector<Vec3> first(mesh.positions.size());
  std::vector<bool> seen(mesh.positions.size(), false);
  for (size_t k = 0; k < mesh.normals.size() && k < mesh.normal_vertex.size(); ++k) {
    const double len = length(mesh.normals[k]);
    if (!(len > 0) || !std::isfinite(len)) continue;  // a zero normal has no direction to lose
    const Vec3 n = (1 / len) * mesh.normals[k];
    const auto v = static_cast<size_t>(mesh.normal_vertex[k]);
    if (!seen[v]) {
      seen[v] = true;
      first[v] = n;
    } else if (length(n - first[v]) > kSame) {
      return true;
    }
  }
  return false;
}

std::vector<Vec3> normalsPerVertex(const Mesh& mesh, std::span<const Vec3> slot_normals) {
  if (!mesh.hasNormals() || slot_normals.size() != mesh.normal_vertex.size()) return {};
  if (hasVertexNormalSlots(mesh)) return {slot_normals.begin(), slot_normals.end()};
  std::vector<Vec3> sum(mesh.positions.size());
  for (size_t k = 0; k < slot_normals.size(); ++k)
    sum[static_cast<size_t>(mesh.normal_vertex[k])] =
        sum[static_cast<size_t>(mesh.normal_vertex[k])] + slot_normals[k];
  for (Vec3& n : sum)
    if (const double len = length(n); len > 0) n = (1 / len) * n;
  return sum;
}

}  // namespace fcd
