// glTF vertices of a mesh. glTF indexes every attribute of a vertex by one index, while a mesh
// indexes positions, texture coordinates and normal slots separately per face corner; a
// position used with several (texture coordinate, normal slot) pairs becomes several glTF
// vertices.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"

namespace fcd {

struct GlbVertices {
  // Per glTF vertex: its position, texture coordinate (-1 for none) and normal slot (-1 for
  // none).
  std::vector<std::uint32_t> position;
  std::vector<std::int32_t> texcoord;
  std::vector<std::int32_t> normal;
  // glTF vertex indices of the faces split into fans around each face's first corner, three
  // per triangle, in face order.
  std::vector<std::uint32_t> triangles;

  std::size_t size() const { return position.size(); }
};

// Vertex i < positions.size() is position i with the (texture coordinate, normal slot) of its
// first corner in face-corner order (none for a position no face uses), so that a mesh without
// seams keeps its vertex order; each further distinct pair at a position is a vertex after
// those, in order of first appearance. Deterministic.
GlbVertices glbVertices(const Mesh& mesh);

// Unit normals per glTF vertex for the rest mesh: the vertex's slot normal, normalised; where
// the vertex has no slot or its normal is zero (normals recomputed per frame leave the rest
// slots zero) the area-weighted normal of the rest faces at its position, and (0, 0, 1) where
// that is zero too.
std::vector<Vec3> glbRestNormals(const Mesh& mesh, const GlbVertices& vertices);

}  // namespace fcd
