#include "deform/normals.h"

namespace fcd {

namespace {

Vec3 normalised(Vec3 v, Vec3 fallback) {
  const double len = length(v);
  return len > 0 ? (1.0 / len) * v : fallback;
}

}  // namespace

void transformNormals(std::span<const Vec3> rest_normals, std::span<const std::int32_t> slot_vertex,
                      std::span<const Mat3> jacobians, std::span<Vec3> out) {
  for (size_t k = 0; k < rest_normals.size(); ++k) {
    const Vec3 n = rest_normals[k];
    out[k] = normalised(cofactor(jacobians[slot_vertex[k]]) * n, normalised(n, n));
  }
}

void recomputeNormals(const Mesh& mesh, std::span<const Vec3> positions, std::span<Vec3> out) {
  for (Vec3& n : out) n = Vec3{};
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
    const Vec3 p0 = positions[mesh.corners[b].v];
    Vec3 area{};
    for (uint32_t k = b + 1; k + 1 < e; ++k)
      area = area + cross(positions[mesh.corners[k].v] - p0, positions[mesh.corners[k + 1].v] - p0);
    for (uint32_t k = b; k < e; ++k) out[mesh.corners[k].v] = out[mesh.corners[k].v] + area;
  }
  for (Vec3& n : out) n = normalised(n, Vec3{0, 0, 1});
}

}  // namespace fcd
