#include "io/formats/glb/glb_vertices.h"

#include <cmath>
#include <unordered_map>

namespace fcd {

namespace {

// A (texture coordinate, normal slot) pair; both -1 for a position no face uses.
std::uint64_t pairKey(const Corner& c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.vt)) << 32) |
         static_cast<std::uint32_t>(c.vn);
}

struct TupleHash {
  std::size_t operator()(const std::pair<std::uint32_t, std::uint64_t>& t) const {
    return std::hash<std::uint64_t>()(t.second * 0x9E3779B97F4A7C15ull ^ t.first);
  }
};

bool usable(const Vec3& n, double len) {
  return len > 0 && std::isfinite(len) && std::isfinite(n.x) && std::isfinite(n.y) &&
         std::isfinite(n.z);
}

}  // namespace

GlbVertices glbVertices(const Mesh& mesh) {
  GlbVertices out;
  const std::size_t points = mesh.positions.size();
  out.position.resize(points);
  out.texcoord.assign(points, -1);
  out.normal.assign(points, -1);
  for (std::size_t i = 0; i < points; ++i) out.position[i] = static_cast<std::uint32_t>(i);
  std::vector<bool> seen(points, false);
  std::vector<std::uint64_t> first(points);
  // Only the pairs beyond a position's first go to the map (most meshes have few seams).
  std::unordered_map<std::pair<std::uint32_t, std::uint64_t>, std::uint32_t, TupleHash> more;
  std::vector<std::uint32_t> vertex_of(mesh.corners.size());
  for (std::size_t k = 0; k < mesh.corners.size(); ++k) {
    const Corner& c = mesh.corners[k];
    const auto v = static_cast<std::uint32_t>(c.v);
    const std::uint64_t key = pairKey(c);
    if (!seen[v]) {
      seen[v] = true;
      first[v] = key;
      out.texcoord[v] = c.vt;
      out.normal[v] = c.vn;
      vertex_of[k] = v;
    } else if (first[v] == key) {
      vertex_of[k] = v;
    } else {
      const auto [it, fresh] = more.try_emplace({v, key}, static_cast<std::uint32_t>(out.size()));
      if (fresh) {
        out.position.push_back(v);
        out.texcoord.push_back(c.vt);
        out.normal.push_back(c.vn);
      }
      vertex_of[k] = it->second;
    }
  }
  out.triangles.reserve(3 * (mesh.corners.size() - 2 * mesh.faceCount()));
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    const std::uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
    for (std::uint32_t k = b + 1; k + 1 < e; ++k)
      out.triangles.insert(out.triangles.end(), {vertex_of[b], vertex_of[k], vertex_of[k + 1]});
  }
  return out;
}

std::vector<Vec3> glbRestNormals(const Mesh& mesh, const GlbVertices& vertices) {
  // The faces' area vectors summed per position, as deform/normals.cpp recomputes normals, so
  // that with --normals recompute the rest normals are the ones recomputed at the rest pose.
  std::vector<Vec3> area(mesh.positions.size());
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    const std::uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
    const Vec3 p0 = mesh.positions[mesh.corners[b].v];
    Vec3 sum{};
    for (std::uint32_t k = b + 1; k + 1 < e; ++k)
      sum = sum + cross(mesh.positions[mesh.corners[k].v] - p0,
                        mesh.positions[mesh.corners[k + 1].v] - p0);
    for (std::uint32_t k = b; k < e; ++k) area[mesh.corners[k].v] = area[mesh.corners[k].v] + sum;
  }
  std::vector<Vec3> out(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::int32_t slot = vertices.normal[i];
    if (slot >= 0) {
      const Vec3 n = mesh.normals[static_cast<std::size_t>(slot)];
      if (const double len = length(n); usable(n, len)) {
        out[i] = (1 / len) * n;
        continue;
      }
    }
    const Vec3 a = area[vertices.position[i]];
    const double len = length(a);
    out[i] = usable(a, len) ? (1 / len) * a : Vec3{0, 0, 1};
  }
  return out;
}

}  // namespace fcd
