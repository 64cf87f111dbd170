// The light kernel and sinCos written once over a lane type, for kernel_sse2.cpp and
// kernel_avx2.cpp. The including file defines `struct V` (the vector type D, its lane count N
// and its operations) and FCD_LANES_NS, a namespace of its own so that nothing compiled here
// with wider instructions is shared with the rest of the program.
//
// Every expression is the scalar one (core/trig.h, deform/combine.cpp, Deformer::run) with its
// operands in the same order: IEEE +, −, × lane by lane give the same doubles as one at a time.
// Constant slots, factors and matrices are not simplified away (x + 0 is not x for x = −0).
// (A sum or product of slots that no source sets is computed once per range instead of per
// group: the same operations on the same constants.)
#pragma once

#include <cstdint>

#include "core/trig.h"
#include "deform/kernel_simd.h"

namespace fcd::kernel_detail {
namespace FCD_LANES_NS {

using D = V::D;
constexpr int N = V::N;

inline D add(D a, D b) {
  return V::add(a, b);
}
inline D sub(D a, D b) {
  return V::sub(a, b);
}
inline D mul(D a, D b) {
  return V::mul(a, b);
}
inline D set1(double x) {
  return V::set1(x);
}

// sinCos of each lane of G vectors, computed side by side (each lane's operations are those of
// one). Lanes the reduction does not cover (|x| > kMaxReduced, NaN, ±inf) are recomputed by the
// scalar function; x = ±0 gives (x, 1) as there.
template <int G>
[[gnu::always_inline]] inline void sinCosG(const D* x, D* s_out, D* c_out) {
  using namespace trig;
  for (int g = 0; g < G; ++g) {
    const D t = add(mul(x[g], set1(kTwoOverPi)), set1(kRound));
    const D k = sub(t, set1(kRound));
    const D r = sub(sub(sub(x[g], mul(k, set1(kP1))), mul(k, set1(kP2))), mul(k, set1(kP3)));
    const D z = mul(r, r);
    D ps = add(set1(-s15), mul(z, set1(s17)));
    ps = add(set1(s13), mul(z, ps));
    ps = add(set1(-s11), mul(z, ps));
    ps = add(set1(s9), mul(z, ps));
    ps = add(set1(-s7), mul(z, ps));
    ps = add(set1(s5), mul(z, ps));
    ps = add(set1(-s3), mul(z, ps));
    const D sin_r = add(r, mul(mul(r, z), ps));
    const D hz = mul(set1(0.5), z), w = sub(set1(1.0), hz);
    D pc = sub(set1(c16), mul(z, set1(c18)));
    pc = add(set1(-c14), mul(z, pc));
    pc = add(set1(c12), mul(z, pc));
    pc = add(set1(-c10), mul(z, pc));
    pc = add(set1(c8), mul(z, pc));
    pc = add(set1(-c6), mul(z, pc));
    pc = add(set1(c4), mul(z, pc));
    const D cos_r = add(w, add(sub(sub(set1(1.0), w), hz), mul(mul(z, z), pc)));
    // t = 1.5·2^52 + k exactly, so the low bits of its representation are k's (mod 4):
    // quadrant q: (sin, cos) = (s, c), (c, −s), (−s, −c), (−c, s).
    const D odd = V::quadrantOdd(t);
    const D sv = V::xorSign(V::select(odd, cos_r, sin_r), V::quadrantSinSign(t));
    const D cv = V::xorSign(V::select(odd, sin_r, cos_r), V::quadrantCosSign(t));
    const D zero = V::eq(x[g], set1(0.0));
    s_out[g] = V::select(zero, x[g], sv);
    c_out[g] = V::select(zero, set1(1.0), cv);
  }
  for (int g = 0; g < G; ++g) {
    const int fallback = V::movemask(V::notLessEqual(V::abs(x[g]), set1(kMaxReduced)));
    if (fallback) {
      alignas(32) double xs[N], ss[N], cs[N];
      V::store(xs, x[g]);
      V::store(ss, s_out[g]);
      V::store(cs, c_out[g]);
      for (int l = 0; l < N; ++l)
        if (fallback & (1 << l)) scalarSinCos(xs[l], &ss[l], &cs[l]);
      s_out[g] = V::load(ss);
      c_out[g] = V::load(cs);
    }
  }
}

inline void sinCosV(D x, D& s_out, D& c_out) {
  sinCosG<1>(&x, &s_out, &c_out);
}

// Three vectors at a time, as the kernel computes its groups, then one, then the scalar tail.
inline void sinCosLanes(const double* x, std::size_t n, double* s, double* c) {
  std::size_t i = 0;
  for (; i + 3 * N <= n; i += 3 * N) {
    D vx[3], vs[3], vc[3];
    for (int g = 0; g < 3; ++g) vx[g] = V::load(x + i + g * N);
    sinCosG<3>(vx, vs, vc);
    for (int g = 0; g < 3; ++g) {
      V::store(s + i + g * N, vs[g]);
      V::store(c + i + g * N, vc[g]);
    }
  }
  for (; i + N <= n; i += N) {
    D vs, vc;
    sinCosV(V::load(x + i), vs, vc);
    V::store(s + i, vs);
    V::store(c + i, vc);
  }
  for (; i < n; ++i) scalarSinCos(x[i], s + i, c + i);
}

// r = a b for row-major 3×3 matrices of lanes: r_ij = (a_i0 b_0j + a_i1 b_1j) + a_i2 b_2j.
inline void mul3(const D* a, const D* b, D* r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[3 * i + j] =
          add(add(mul(a[3 * i], b[j]), mul(a[3 * i + 1], b[3 + j])), mul(a[3 * i + 2], b[6 + j]));
}

// The frame's constants, broadcast once per call.
struct Consts {
  D consts[27];
  D weight[27][4], bias[27];
  D pivot[3], angle_scale;
  D factor[3][9], f10[9], rot[9], ident[9];
  // For kStep 2, R = T F10: row kAxis of T is the identity's, so that row of R is constant,
  // and T's other rows have 0 in column kAxis, a constant term 0 · F10[kAxis][j].
  D r_axis_row[3], zero_term[3];
};

inline void makeConsts(const LaneFrame& f, Consts& k) {
  for (int s = 0; s < 27; ++s) k.consts[s] = set1(f.consts[s]);
  for (int j = 0; j < f.count; ++j) {
    for (int t = 0; t < 4; ++t) k.weight[j][t] = set1(f.sources[j].weight[t]);
    k.bias[j] = set1(f.sources[j].bias);
  }
  for (int a = 0; a < 3; ++a) k.pivot[a] = set1(f.pivot[a]);
  k.angle_scale = set1(f.angle_scale);
  for (int e = 0; e < 9; ++e) {
    for (int s = 0; s < 3; ++s) k.factor[s][e] = set1(f.factor[s][e]);
    k.f10[e] = set1(f.f10[e]);
    k.rot[e] = set1(f.rot[e]);
    k.ident[e] = set1(e % 4 == 0 ? 1.0 : 0.0);
  }
  const int a = f.axis;
  const double* m = f.f10;
  for (int j = 0; j < 3; ++j) {
    // The scalar product's terms for T's identity row: (e0·m0j + e1·m1j) + e2·m2j.
    const double e0 = a == 0 ? 1.0 : 0.0, e1 = a == 1 ? 1.0 : 0.0, e2 = a == 2 ? 1.0 : 0.0;
    k.r_axis_row[j] = set1((e0 * m[j] + e1 * m[3 + j]) + e2 * m[6 + j]);
    const double zero = 0.0;  // T[i][axis] for i ≠ axis
    k.zero_term[j] = set1(zero * m[3 * a + j]);
  }
}

// A source's blend as the range reads it: its own copies of the pointers and constants, so
// that stores of positions (doubles) need not make the compiler read the frame again.
struct RangeSource {
  int terms;
  bool has_bias;
  const double* table[4];
  D weight[4], bias;
};

// The frame's constants for one range: the sources, where each slot's value is, and the sums
// and products of slots that no source sets, computed once (the same operations, so the same
// doubles, as per group).
struct RangeConsts {
  int count;
  RangeSource src[27];
  const D* slot[27];
  int source_of[27];  // the source that sets slot s, or -1: its constant
  bool t_const[3], s_const[3], angle_const;
  D t[3], s[3], angle_sum;
};

inline void makeRange(const LaneFrame& f, const Consts& k, RangeConsts& r) {
  r.count = f.count;
  bool set[27] = {};
  for (int s = 0; s < 27; ++s) {
    r.slot[s] = &k.consts[s];
    r.source_of[s] = -1;
  }
  for (int j = 0; j < f.count; ++j) {
    const LaneFrame::Source& src = f.sources[j];
    RangeSource& rs = r.src[j];
    rs.terms = src.terms;
    rs.has_bias = src.bias != 0.0;
    for (int t = 0; t < 4; ++t) {
      rs.table[t] = src.table[t];
      rs.weight[t] = k.weight[j][t];
    }
    rs.bias = k.bias[j];
    r.source_of[src.slot] = j;
    set[src.slot] = true;
  }
  // Only slots no source sets are read here.
  const auto val = [&r](int s) { return *r.slot[s]; };
  for (int a = 0; a < 3; ++a) {
    const int ts = 3 * a, ss = 9 + 3 * a;
    r.t_const[a] = !set[ts] && !set[ts + 1] && !set[ts + 2];
    r.s_const[a] = !set[ss] && !set[ss + 1] && !set[ss + 2];
    if (r.t_const[a]) r.t[a] = add(add(val(ts), val(ts + 1)), val(ts + 2));
    if (r.s_const[a]) r.s[a] = mul(mul(val(ss), val(ss + 1)), val(ss + 2));
  }
  const int b = 18 + 3 * f.axis;
  r.angle_const = f.step >= 0 && !set[b] && !set[b + 1] && !set[b + 2];
  if (r.angle_const) r.angle_sum = add(add(val(b), val(b + 1)), val(b + 2));
}

// G groups of N vertices, the first starting at vertex v, into q (x, y, z interleaved). The
// groups are independent; computing them side by side lets their latency chains (the table
// reads, sinCos) overlap.
template <int G, int kStep, int kAxis>
[[gnu::always_inline]] inline void deformGroups(const Consts& k, const RangeConsts& r,
                                                const double* rest, std::size_t v, double* q) {
  D sv[G][27];
  for (int j = 0; j < r.count; ++j) {
    const RangeSource& src = r.src[j];
    for (int g = 0; g < G; ++g) {
      const std::size_t w = v + static_cast<std::size_t>(g * N);
      D a = mul(src.weight[0], V::load(src.table[0] + w));
      if (src.terms > 1) a = add(a, mul(src.weight[1], V::load(src.table[1] + w)));
      if (src.terms > 2) a = add(a, mul(src.weight[2], V::load(src.table[2] + w)));
      if (src.terms > 3) a = add(a, mul(src.weight[3], V::load(src.table[3] + w)));
      if (src.has_bias) a = add(src.bias, a);
      sv[g][j] = a;
    }
  }
  const auto val = [&](int g, int s) {
    const int j = r.source_of[s];
    return j >= 0 ? sv[g][j] : *r.slot[s];
  };
  // combineFactors: t, s by axis; r only for the turning axis (the others are not read).
  D t[G][3], s[G][3], px[G], py[G], pz[G];
  for (int g = 0; g < G; ++g) {
    for (int a = 0; a < 3; ++a) {
      t[g][a] =
          r.t_const[a] ? r.t[a] : add(add(val(g, 3 * a), val(g, 3 * a + 1)), val(g, 3 * a + 2));
      s[g][a] = r.s_const[a]
                    ? r.s[a]
                    : mul(mul(val(g, 9 + 3 * a), val(g, 9 + 3 * a + 1)), val(g, 9 + 3 * a + 2));
    }
    V::loadXYZ(rest + 3 * (v + static_cast<std::size_t>(g * N)), px[g], py[g], pz[g]);
  }
  D gv[G][3];
  for (int g = 0; g < G; ++g) {
    gv[g][0] = mul(s[g][0], sub(px[g], k.pivot[0]));
    gv[g][1] = mul(s[g][1], sub(py[g], k.pivot[1]));
    gv[g][2] = mul(s[g][2], sub(pz[g], k.pivot[2]));
  }
  D r_all[G][9];
  if constexpr (kStep >= 0) {
    constexpr int pi = (kAxis + 1) % 3, pj = (kAxis + 2) % 3;  // the plane turned about kAxis
    constexpr int b = 18 + 3 * kAxis;
    D sn[G], cs[G];
    if constexpr (G == 1) {
      const D sum = r.angle_const ? r.angle_sum : add(add(val(0, b), val(0, b + 1)), val(0, b + 2));
      sinCosV(mul(sum, k.angle_scale), sn[0], cs[0]);
    } else {
      D angle[G];
      for (int g = 0; g < G; ++g) {
        const D sum =
            r.angle_const ? r.angle_sum : add(add(val(g, b), val(g, b + 1)), val(g, b + 2));
        angle[g] = mul(sum, k.angle_scale);
      }
      sinCosG<G>(angle, sn, cs);
    }
    for (int g = 0; g < G; ++g) {
      D turned[9];
      for (int e = 0; e < 9; ++e) turned[e] = k.ident[e];
      turned[3 * pi + pi] = cs[g];
      turned[3 * pi + pj] = V::neg(sn[g]);
      turned[3 * pj + pi] = sn[g];
      turned[3 * pj + pj] = cs[g];
      if constexpr (kStep == 2) {
        // R = T F10 as mul3 computes it, with the constant row and terms taken from k.
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) {
            if (i == kAxis) {
              r_all[g][3 * i + j] = k.r_axis_row[j];
              continue;
            }
            D term[3];
            for (int c = 0; c < 3; ++c)
              term[c] = c == kAxis ? k.zero_term[j] : mul(turned[3 * i + c], k.f10[3 * c + j]);
            r_all[g][3 * i + j] = add(add(term[0], term[1]), term[2]);
          }
        }
      } else {
        D r10[9];
        const D* F0 = kStep == 0 ? turned : k.factor[0];
        const D* F1 = kStep == 1 ? turned : k.factor[1];
        mul3(F1, F0, r10);
        mul3(k.factor[2], r10, r_all[g]);
      }
    }
  }
  for (int g = 0; g < G; ++g) {
    const D* R = kStep >= 0 ? r_all[g] : k.rot;
    D o[3];
    for (int a = 0; a < 3; ++a) {
      const D rg = add(add(mul(R[3 * a], gv[g][0]), mul(R[3 * a + 1], gv[g][1])),
                       mul(R[3 * a + 2], gv[g][2]));
      o[a] = add(add(k.pivot[a], rg), t[g][a]);
    }
    V::storeXYZ(q + 3 * static_cast<std::size_t>(g * N), o[0], o[1], o[2]);
  }
}

// A hint to load p[i] into the cache; p + i may lie past the array (a prefetch never faults),
// so it is formed as an address, not a pointer.
inline void prefetch(const double* p, std::size_t i) {
  __builtin_prefetch(
      reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(p) + i * sizeof(double)));
}

template <int kStep, int kAxis>
void deformRange(const LaneFrame& f, const Consts& k, const double* rest, std::size_t begin,
                 std::size_t n, double* out) {
  RangeConsts r;
  makeRange(f, k, r);
  std::size_t i = 0;
  for (; i + 3 * N <= n; i += 3 * N) {
    // At a million vertices the tables and positions stream from memory: ask for them 1 KB
    // (128 vertices) ahead, every cache line of this step's span.
    const std::size_t w = begin + i + 128;
    for (int j = 0; j < r.count; ++j)
      for (int t = 0; t < r.src[j].terms; ++t) {
        prefetch(r.src[j].table[t], w);
        prefetch(r.src[j].table[t], w + 8);
      }
    for (std::size_t l = 0; l < 3 * 3 * N; l += 8) prefetch(rest, 3 * w + l);
    deformGroups<3, kStep, kAxis>(k, r, rest, begin + i, out + 3 * i);
  }
  for (; i < n; i += N) deformGroups<1, kStep, kAxis>(k, r, rest, begin + i, out + 3 * i);
}

inline void deformLanes(const LaneFrame& f, const double* rest, std::size_t begin, std::size_t n,
                        double* out) {
  Consts k;
  makeConsts(f, k);
  using Range =
      void (*)(const LaneFrame&, const Consts&, const double*, std::size_t, std::size_t, double*);
  // Which step and axis turn is fixed for the frame: chosen once, not per group.
  static constexpr Range kRanges[3][3] = {
      {deformRange<0, 0>, deformRange<0, 1>, deformRange<0, 2>},
      {deformRange<1, 0>, deformRange<1, 1>, deformRange<1, 2>},
      {deformRange<2, 0>, deformRange<2, 1>, deformRange<2, 2>}};
  if (f.step < 0)
    deformRange<-1, 0>(f, k, rest, begin, n, out);
  else
    kRanges[f.step][f.axis](f, k, rest, begin, n, out);
}

}  // namespace FCD_LANES_NS
}  // namespace fcd::kernel_detail
