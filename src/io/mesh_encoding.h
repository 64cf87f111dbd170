// What several writers need from a mesh and one frame of it: triangles and one normal per vertex.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"

namespace fcd {

// Position indices of the mesh's faces split into triangles as fans around each face's first
// corner, three per triangle, in face order.
std::vector<std::uint32_t> fanTriangles(const Mesh& mesh);

// One unit normal per position from |slot_normals| (the frame's normals, one per normal slot of
// |mesh|): the slot itself where a vertex has one slot, the normalised sum of its slots where
// it has several (hard edges), and zero for a vertex without any. Empty when |mesh| has no
// normals.
std::vector<Vec3> normalsPerVertex(const Mesh& mesh, std::span<const Vec3> slot_normals);

// Whether normalsPerVertex loses something of the mesh's normals: a vertex whose slots point in
// directions that differ by more than rounding (a hard edge). Slots of one vertex that point
// the same way stay so in every frame (a slot's deformed normal depends on its vertex and its
// rest normal only, and is normalised), so the rest mesh decides.
bool normalsDifferAtAVertex(const Mesh& mesh);

// Whether the mesh's normals are exactly one slot per vertex, in vertex order.
bool hasVertexNormalSlots(const Mesh& mesh);

}  // namespace fcd
