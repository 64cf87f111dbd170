// The 4-lane copy of the Bernstein lattice sum, compiled with -mavx2 (and without FMA); called
// only where the CPU has AVX2 (lattice.cpp asks).
#include "deform/lattice_lanes.h"

namespace fcd::lattice_lanes {

std::size_t bernsteinDisplacementsAvx2(const int points[3], const Vec3* delta, const Vec3* coords,
                                       std::size_t n, Vec3* out) {
  return bernsteinDisplacements<Lanes4>(points, delta, coords, n, out);
}

}  // namespace fcd::lattice_lanes
