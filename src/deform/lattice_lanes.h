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

// The same for a degree known when compiling: the triangle stays in registers instead of
// going through memory at every step (the same operations, so the same doubles).
template <int N, class V>
inline void bernsteinOf(V u, V* b) {
  const V t = 1.0 - u;
  V c[N + 1];
  c[0] = V{} + 1.0;
  for (int r = 1; r <= N; ++r) {
    c[r] = u * c[r - 1];
    for (int i = r - 1; i >= 1; --i) c[i] = t * c[i] + u * c[i - 1];
    c[0] = t * c[0];
  }
  for (int i = 0; i <= N; ++i) b[i] = c[i];
}

// bernstein, through bernsteinOf for the degrees of small lattices.
template <class V>
inline void bernsteinAny(int n, V u, V* b) {
  switch (n) {
    case 1:
      return bernsteinOf<1>(u, b);
    case 2:
      return bernsteinOf<2>(u, b);
    case 3:
      return bernsteinOf<3>(u, b);
    case 4:
      return bernsteinOf<4>(u, b);
    case 5:
      return bernsteinOf<5>(u, b);
    case 6:
      return bernsteinOf<6>(u, b);
    case 7:
      return bernsteinOf<7>(u, b);
    default:
      return bernstein(n, u, b);
  }
}

// kGroups groups of lanes from coords[0, kGroups · lanes) into out: each offset, broadcast
// once, serves every group (half the loads with two), and the groups' sums are independent.
template <class V, int kGroups>
void bernsteinGroups(const int points[3], const Vec3* delta, const Vec3* coords, Vec3* out) {
  constexpr int kLanes = sizeof(V) / sizeof(double);
  const int l = points[0], m = points[1], depth = points[2];
  const V zero{}, one = zero + 1.0;
  V basis[kGroups][3][kMaxPoints];
  for (int g = 0; g < kGroups; ++g)
    for (int a = 0; a < 3; ++a) {
      V u;
      for (int lane = 0; lane < kLanes; ++lane) {
        const Vec3& c = coords[g * kLanes + lane];
        u[lane] = a == 0 ? c.x : (a == 1 ? c.y : c.z);
      }
      // std::clamp(u, 0, 1): below 0 is 0, above 1 is 1, else u itself (−0 stays −0).
      u = u < zero ? zero : (one < u ? one : u);
      bernsteinAny(points[a] - 1, u, basis[g][a]);
    }
  V dx[kGroups], dy[kGroups], dz[kGroups];
  for (int g = 0; g < kGroups; ++g) dx[g] = dy[g] = dz[g] = zero;
  for (int k = 0; k < depth; ++k) {
    V vx[kGroups], vy[kGroups], vz[kGroups];
    for (int g = 0; g < kGroups; ++g) vx[g] = vy[g] = vz[g] = zero;
    for (int j = 0; j < m; ++j) {
      const Vec3* row = delta + (static_cast<std::size_t>(k) * m + j) * l;
      V ux[kGroups], uy[kGroups], uz[kGroups];
      for (int g = 0; g < kGroups; ++g) ux[g] = uy[g] = uz[g] = zero;
      for (int i = 0; i < l; ++i) {
        const double x = row[i].x, y = row[i].y, z = row[i].z;
        for (int g = 0; g < kGroups; ++g) {
          const V w = basis[g][0][i];
          ux[g] = ux[g] + w * x;
          uy[g] = uy[g] + w * y;
          uz[g] = uz[g] + w * z;
        }
      }
      for (int g = 0; g < kGroups; ++g) {
        const V w = basis[g][1][j];
        vx[g] = vx[g] + w * ux[g];
        vy[g] = vy[g] + w * uy[g];
        vz[g] = vz[g] + w * uz[g];
      }
    }
    for (int g = 0; g < kGroups; ++g) {
      const V w = basis[g][2][k];
      dx[g] = dx[g] + w * vx[g];
      dy[g] = dy[g] + w * vy[g];
      dz[g] = dz[g] + w * vz[g];
    }
  }
  for (int g = 0; g < kGroups; ++g)
    for (int lane = 0; lane < kLanes; ++lane) {
      Vec3& o = out[g * kLanes + lane];
      o.x = dx[g][lane];
      o.y = dy[g][lane];
      o.z = dz[g][lane];
    }
}

// Displacements of the vertices at normalised coordinates coords[0, n) into out; returns how
// many it did (a multiple of the lane count: the caller does the rest one at a time).
// Plain ints and pointers only: an inline function of another header used here could be
// emitted with AVX2 instructions and chosen by the linker for callers on any CPU.
template <class V>
std::size_t bernsteinDisplacements(const int points[3], const Vec3* delta, const Vec3* coords,
                                   std::size_t n, Vec3* out) {
  constexpr std::size_t kLanes = sizeof(V) / sizeof(double);
  std::size_t done = 0;
  for (; done + 2 * kLanes <= n; done += 2 * kLanes)
    bernsteinGroups<V, 2>(points, delta, coords + done, out + done);
  for (; done + kLanes <= n; done += kLanes)
    bernsteinGroups<V, 1>(points, delta, coords + done, out + done);
  return done;
}

// The 4-lane instance, in lattice_avx2.cpp.
std::size_t bernsteinDisplacementsAvx2(const int points[3], const Vec3* delta, const Vec3* coords,
                                       std::size_t n, Vec3* out);

}  // namespace fcd::lattice_lanes
