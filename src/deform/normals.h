// Normals of a deformed frame.
#pragma once

#include <span>

#include "core/vec.h"
#include "mesh/mesh.h"

namespace fcd {

enum class NormalsMode { Analytic, Recompute, None };

// Barr's rule: n' ∝ cof(J) n, with J the Jacobian at the slot's vertex, normalised. Where
// cof(J) n vanishes (a deformation that collapses the surface) the rest normal is kept.
void transformNormals(std::span<const Vec3> rest_normals, std::span<const std::int32_t> slot_vertex,
                      std::span<const Mat3> jacobians, std::span<Vec3> out);

// Area-weighted vertex normals of the deformed faces (each polygon fanned from its first
// corner), one per vertex, accumulated in face order so the result is deterministic.
void recomputeNormals(const Mesh& mesh, std::span<const Vec3> positions, std::span<Vec3> out);

}  // namespace fcd
