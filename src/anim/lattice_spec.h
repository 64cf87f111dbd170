// A deformer's free-form deformation lattice (description version 2; Sederberg and Parry 1986,
// animated as Coquillart and Jancene 1991): l × m × n control points on the uniform grid of the
// deformer's domain, optionally offset by keys, then moved by the deformer's channels; the mesh
// follows the lattice's displacement (deform/lattice.h).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/vec.h"

namespace fcd {

// The spatial weights: Sederberg–Parry's Bernstein basis, or Blender's Lattice B-spline and
// linear interpolation on the index coordinates.
enum class LatticeInterpolation { Bernstein, BSpline, Linear };

// How keyed offsets combine in time.
enum class LatticeBlend { Linear, Step, Smooth };

struct LatticeKey {
  double frame = 0;
  std::vector<Vec3> offsets;  // l·m·n, i fastest, then j, then k, in local units
};

struct LatticeSpec {
  std::array<int, 3> points{2, 2, 2};
  LatticeInterpolation interpolation = LatticeInterpolation::Bernstein;
  LatticeBlend blend = LatticeBlend::Linear;
  std::vector<LatticeKey> keys;  // frames strictly increasing; empty: no offsets

  std::size_t count() const {
    return static_cast<std::size_t>(points[0]) * static_cast<std::size_t>(points[1]) *
           static_cast<std::size_t>(points[2]);
  }
};

// Checked before anything is allocated (docs/robustness.md). 64³ is exactly 2^18, so the second
// limit holds whenever the first does; both are checked so that either may change alone.
inline constexpr int kMaxLatticePointsPerAxis = 64;
inline constexpr std::size_t kMaxLatticePoints = std::size_t{1} << 18;

}  // namespace fcd
