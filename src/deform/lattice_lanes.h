// The Bernstein lattice's displacement for several vertices at once, one vertex a lane.
//
// A Bernstein lattice's support is the whole grid at every point, so every lane reads the same
// control point at the same step: the offsets are broadcast and only the weights differ. Each
// lane performs the operations of latticeDisplacementAt (lattice.cpp), in the same order
// (clamp, de Casteljau's triangle, the sums over u, then v, then w), less the additions of
// the products to +0 that start its sums (bernsteinGroups says why the doubles are still the
// same); the build has no contraction (-ffp-contract=off) and the AVX2 copy is compiled
// without FMA. Included by lattice.cpp (2 lanes, SSE2) and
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
  // Unrolled whole, so that c stays in registers (GCC otherwise keeps it on the stack for the
  // larger degrees and copies it out through general registers).
#pragma GCC unroll 8
  for (int r = 1; r <= N; ++r) {
    c[r] = u * c[r - 1];
#pragma GCC unroll 8
    for (int i = r - 1; i >= 1; --i) c[i] = t * c[i] + u * c[i - 1];
    c[0] = t * c[0];
  }
#pragma GCC unroll 8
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
// kL is points[0] when it is known here (0: read at run time), so that the innermost sum
// unrolls with its weights in registers.
//
// Every sum starts from its first product where the scalar sum starts from +0 and adds that
// product: the two agree in value at every step, so in bits except for the sign of a zero.
// A sum started from +0 is never −0 (in rounding to nearest, x + y is −0 only when both are
// −0), so adding +0 to the totals, at the very end, gives the scalar doubles, with a third of
// the additions.
template <class V, int kGroups, int kL>
void bernsteinGroups(const int points[3], const Vec3* delta, const Vec3* coords, Vec3* out) {
  constexpr int kLanes = sizeof(V) / sizeof(double);
  constexpr int kU = kL > 0 ? kL : kMaxPoints;
  const int l = kL > 0 ? kL : points[0], m = points[1], depth = points[2];
  const V zero{}, one = zero + 1.0;
  // One direction's coordinates of the group's lanes, clamped as std::clamp(u, 0, 1) clamps:
  // below 0 is 0, above 1 is 1, else u itself (−0 stays −0).
  const auto clamped = [&](int g, int a) {
    V u;
    for (int lane = 0; lane < kLanes; ++lane) {
      const Vec3& c = coords[g * kLanes + lane];
      u[lane] = a == 0 ? c.x : (a == 1 ? c.y : c.z);
    }
    return u < zero ? zero : (one < u ? one : u);
  };
  V wu[kGroups][kU], wv[kGroups][kMaxPoints], ww[kGroups][kMaxPoints];
  for (int g = 0; g < kGroups; ++g) {
    if constexpr (kL > 0)
      bernsteinOf<kL - 1>(clamped(g, 0), wu[g]);
    else
      bernsteinAny(l - 1, clamped(g, 0), wu[g]);
    bernsteinAny(m - 1, clamped(g, 1), wv[g]);
    bernsteinAny(depth - 1, clamped(g, 2), ww[g]);
  }
  // x, y and z of every group.
  struct Sum {
    V x[kGroups], y[kGroups], z[kGroups];
  };
  // Σ_i u_i δ_ijk for the row (j, k).
  const auto rowSum = [&](int j, int k) {
    const Vec3* p = delta + (static_cast<std::size_t>(k) * m + j) * l;
    Sum s;
    for (int g = 0; g < kGroups; ++g) {
      const V w = wu[g][0];
      s.x[g] = w * p[0].x;
      s.y[g] = w * p[0].y;
      s.z[g] = w * p[0].z;
    }
    for (int i = 1; i < l; ++i) {
      const double x = p[i].x, y = p[i].y, z = p[i].z;
      for (int g = 0; g < kGroups; ++g) {
        const V w = wu[g][i];
        s.x[g] = s.x[g] + w * x;
        s.y[g] = s.y[g] + w * y;
        s.z[g] = s.z[g] + w * z;
      }
    }
    return s;
  };
  // w[at] · s, the first term of a sum, and to + w[at] · s, the next ones.
  const auto first = [](const V(*w)[kMaxPoints], int at, const Sum& s) {
    Sum to;
    for (int g = 0; g < kGroups; ++g) {
      to.x[g] = w[g][at] * s.x[g];
      to.y[g] = w[g][at] * s.y[g];
      to.z[g] = w[g][at] * s.z[g];
    }
    return to;
  };
  const auto add = [](Sum& to, const V(*w)[kMaxPoints], int at, const Sum& s) {
    for (int g = 0; g < kGroups; ++g) {
      to.x[g] = to.x[g] + w[g][at] * s.x[g];
      to.y[g] = to.y[g] + w[g][at] * s.y[g];
      to.z[g] = to.z[g] + w[g][at] * s.z[g];
    }
  };
  // Σ_j v_j Σ_i u_i δ_ijk for the plane k.
  const auto planeSum = [&](int k) {
    Sum v = first(wv, 0, rowSum(0, k));
    for (int j = 1; j < m; ++j) add(v, wv, j, rowSum(j, k));
    return v;
  };
  Sum d = first(ww, 0, planeSum(0));
  for (int k = 1; k < depth; ++k) add(d, ww, k, planeSum(k));
  for (int g = 0; g < kGroups; ++g)
    for (int lane = 0; lane < kLanes; ++lane) {
      Vec3& o = out[g * kLanes + lane];
      o.x = (d.x[g] + zero)[lane];
      o.y = (d.y[g] + zero)[lane];
      o.z = (d.z[g] + zero)[lane];
    }
}

// Two groups at a time share the broadcasts of the general sum; with its u weights in
// registers (kL known) one group fits the 16 vector registers, where two would spill.
template <class V, int kL>
std::size_t bernsteinRuns(const int points[3], const Vec3* delta, const Vec3* coords, std::size_t n,
                          Vec3* out) {
  constexpr std::size_t kLanes = sizeof(V) / sizeof(double);
  std::size_t done = 0;
  for (; kL == 0 && done + 2 * kLanes <= n; done += 2 * kLanes)
    bernsteinGroups<V, 2, kL>(points, delta, coords + done, out + done);
  for (; done + kLanes <= n; done += kLanes)
    bernsteinGroups<V, 1, kL>(points, delta, coords + done, out + done);
  return done;
}

// Displacements of the vertices at normalised coordinates coords[0, n) into out; returns how
// many it did (a multiple of the lane count: the caller does the rest one at a time).
// Plain ints and pointers only: an inline function of another header used here could be
// emitted with AVX2 instructions and chosen by the linker for callers on any CPU.
template <class V>
std::size_t bernsteinDisplacements(const int points[3], const Vec3* delta, const Vec3* coords,
                                   std::size_t n, Vec3* out) {
  switch (points[0]) {
    case 2:
      return bernsteinRuns<V, 2>(points, delta, coords, n, out);
    case 3:
      return bernsteinRuns<V, 3>(points, delta, coords, n, out);
    case 4:
      return bernsteinRuns<V, 4>(points, delta, coords, n, out);
    default:
      return bernsteinRuns<V, 0>(points, delta, coords, n, out);
  }
}

// The 4-lane instance, in lattice_avx2.cpp.
std::size_t bernsteinDisplacementsAvx2(const int points[3], const Vec3* delta, const Vec3* coords,
                                       std::size_t n, Vec3* out);

}  // namespace fcd::lattice_lanes
