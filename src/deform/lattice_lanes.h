// The Bernstein lattice's displacement for several vertices at once, one vertex a lane.
//
// A Bernstein lattice's support is the whole grid at every point, so every lane reads the same
// control point at the same step: the offsets are broadcast and only the weights differ. Each
// lane performs exactly the operations of latticeDisplacementAt (lattice.cpp), in the same
// order (clamp, de Casteljau's triangle, the sums over u, then v, then w, each started from
// +0), so the doubles are the same; the build has no contraction (-ffp-contract=off) and the
// AVX2 copy is compiled without FMA. Included by lattice.cpp (2 lanes, SSE2) and
// lattice_avx2.cpp (4 lanes).
#pragma once

#include <cstddef>

#include "core/vec.h"

namespace fcd::lattice_lanes {

inline constexpr int kMaxPoints = 64;  // per direction: kMaxLatticePointsPerAxis

typedef double Lanes2 __attribute__((vector_size(16)));
typedef double Lanes4 __attribute__((vector_size(32)));

// B_i^n(u) per lane, as lattice.cpp's bernstein().
template <class V>
inline void bernstein(int n, V u, V* b) {
  const V t = 1.0 - u;
  b[0] = V{} + 1.0;
  for (int r = 1; r <= n; ++r) {
    b[r] = u * b[r - 1];
    for (int i = r - 1; i >= 1; --i) b[i] = t * b[i] + u * b[i - 1];
    b[0] = t * b[0];
  }
}

// Displacements of the vertices at normalised coordinates coords[0, n) into out; returns how
// many it did (a multiple of the lane count: the caller does the rest one at a time).
// Plain ints and pointers only: an inline function of another header used here could be
// emitted with AVX2 instructions and chosen by the linker for callers on any CPU.
template <class V>
std::size_t bernsteinDisplacements(const int points[3], const Vec3* delta, const Vec3* coords,
                                   std::size_t n, Vec3* out) {
  constexpr int kLanes = sizeof(V) / sizeof(double);
  const int l = points[0], m = points[1], depth = points[2];
  const V zero{}, one = zero + 1.0;
  std::size_t done = 0;
  for (; done + kLanes <= n; done += kLanes) {
    V basis[3][kMaxPoints];
    for (int a = 0; a < 3; ++a) {
      V u;
      for (int lane = 0; lane < kLanes; ++lane) {
        const Vec3& c = coords[done + lane];
        u[lane] = a == 0 ? c.x : (a == 1 ? c.y : c.z);
      }
      // std::clamp(u, 0, 1): below 0 is 0, above 1 is 1, else u itself (−0 stays −0).
      u = u < zero ? zero : (one < u ? one : u);
      bernstein(points[a] - 1, u, basis[a]);
    }
    V dx = zero, dy = zero, dz = zero;
    for (int k = 0; k < depth; ++k) {
      V vx = zero, vy = zero, vz = zero;
      for (int j = 0; j < m; ++j) {
        const Vec3* row = delta + (static_cast<std::size_t>(k) * m + j) * l;
        V ux = zero, uy = zero, uz = zero;
        for (int i = 0; i < l; ++i) {
          const V w = basis[0][i];
          ux = ux + w * row[i].x;
          uy = uy + w * row[i].y;
          uz = uz + w * row[i].z;
        }
        const V w = basis[1][j];
        vx = vx + w * ux;
        vy = vy + w * uy;
        vz = vz + w * uz;
      }
      const V w = basis[2][k];
      dx = dx + w * vx;
      dy = dy + w * vy;
      dz = dz + w * vz;
    }
    for (int lane = 0; lane < kLanes; ++lane) {
      out[done + lane].x = dx[lane];
      out[done + lane].y = dy[lane];
      out[done + lane].z = dz[lane];
    }
  }
  return done;
}

// The 4-lane instance, in lattice_avx2.cpp.
std::size_t bernsteinDisplacementsAvx2(const int points[3], const Vec3* delta, const Vec3* coords,
                                       std::size_t n, Vec3* out);

}  // namespace fcd::lattice_lanes
