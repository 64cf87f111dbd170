// The light kernel and sinCos written once over a lane type, for kernel_sse2.cpp and
// kernel_avx2.cpp. The including file defines `struct V` (the vector type D, its lane count N
// and its operations) and FCD_LANES_NS, a namespace of its own so that nothing compiled here
// with wider instructions is shared with the rest of the program.
//
// Every expression is the scalar one (core/trig.h, deform/combine.cpp, Deformer::run) with its
// operands in the same order: IEEE +, −, × lane by lane give the same doubles as one at a time.
// Constant slots, factors and matrices are not simplified away (x + 0 is not x for x = −0).
#pragma once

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

// sinCos of each lane. Lanes the reduction does not cover (|x| > kMaxReduced, NaN, ±inf) are
// recomputed by the scalar function; x = ±0 gives (x, 1) as there.
inline void sinCosV(D x, D& s_out, D& c_out) {
  using namespace trig;
  const D t = add(mul(x, set1(kTwoOverPi)), set1(kRound));
  const D k = sub(t, set1(kRound));
  const D r = sub(sub(sub(x, mul(k, set1(kP1))), mul(k, set1(kP2))), mul(k, set1(kP3)));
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
  D s = V::xorSign(V::select(odd, cos_r, sin_r), V::quadrantSinSign(t));
  D c = V::xorSign(V::select(odd, sin_r, cos_r), V::quadrantCosSign(t));
  const D zero = V::eq(x, set1(0.0));
  s = V::select(zero, x, s);
  c = V::select(zero, set1(1.0), c);
  const int fallback = V::movemask(V::notLessEqual(V::abs(x), set1(kMaxReduced)));
  if (fallback) {
    alignas(32) double xs[N], ss[N], cs[N];
    V::store(xs, x);
    V::store(ss, s);
    V::store(cs, c);
    for (int l = 0; l < N; ++l)
      if (fallback & (1 << l)) scalarSinCos(xs[l], &ss[l], &cs[l]);
    s = V::load(ss);
    c = V::load(cs);
  }
  s_out = s;
  c_out = c;
}

inline void sinCosLanes(const double* x, std::size_t n, double* s, double* c) {
  std::size_t i = 0;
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

// One group of N vertices starting at vertex v, into q (x, y, z interleaved). The sources'
// values go to sv; slot[s] points at slot s's value, there or at its constant (no copying).
template <int kStep, int kAxis>
inline void deformGroup(const LaneFrame& f, const Consts& k, const D* const* slot, D* sv,
                        const double* rest, std::size_t v, double* q) {
  for (int j = 0; j < f.count; ++j) {
    const LaneFrame::Source& src = f.sources[j];
    D a = mul(k.weight[j][0], V::load(src.table[0] + v));
    if (src.terms > 1) a = add(a, mul(k.weight[j][1], V::load(src.table[1] + v)));
    if (src.terms > 2) a = add(a, mul(k.weight[j][2], V::load(src.table[2] + v)));
    if (src.terms > 3) a = add(a, mul(k.weight[j][3], V::load(src.table[3] + v)));
    if (src.bias != 0.0) a = add(k.bias[j], a);
    sv[j] = a;
  }
  const auto val = [slot](int s) { return *slot[s]; };
  // combineFactors: t, s by axis; r only for the turning axis (the others are not read).
  D t[3], s[3];
  for (int a = 0; a < 3; ++a) {
    t[a] = add(add(val(3 * a), val(3 * a + 1)), val(3 * a + 2));
    s[a] = mul(mul(val(9 + 3 * a), val(9 + 3 * a + 1)), val(9 + 3 * a + 2));
  }
  D px, py, pz;
  V::loadXYZ(rest + 3 * v, px, py, pz);
  const D g[3] = {mul(s[0], sub(px, k.pivot[0])), mul(s[1], sub(py, k.pivot[1])),
                  mul(s[2], sub(pz, k.pivot[2]))};
  D r_all[9];
  const D* R = k.rot;
  if constexpr (kStep >= 0) {
    constexpr int pi = (kAxis + 1) % 3, pj = (kAxis + 2) % 3;  // the plane turned about kAxis
    const int b = 18 + 3 * kAxis;
    const D angle = mul(add(add(val(b), val(b + 1)), val(b + 2)), k.angle_scale);
    D sn, cs;
    sinCosV(angle, sn, cs);
    D turned[9];
    for (int e = 0; e < 9; ++e) turned[e] = k.ident[e];
    turned[3 * pi + pi] = cs;
    turned[3 * pi + pj] = V::neg(sn);
    turned[3 * pj + pi] = sn;
    turned[3 * pj + pj] = cs;
    if constexpr (kStep == 2) {
      // R = T F10 as mul3 computes it, with the constant row and terms taken from k.
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          if (i == kAxis) {
            r_all[3 * i + j] = k.r_axis_row[j];
            continue;
          }
          D term[3];
          for (int c = 0; c < 3; ++c)
            term[c] = c == kAxis ? k.zero_term[j] : mul(turned[3 * i + c], k.f10[3 * c + j]);
          r_all[3 * i + j] = add(add(term[0], term[1]), term[2]);
        }
      }
    } else {
      D r10[9];
      const D* F0 = kStep == 0 ? turned : k.factor[0];
      const D* F1 = kStep == 1 ? turned : k.factor[1];
      mul3(F1, F0, r10);
      mul3(k.factor[2], r10, r_all);
    }
    R = r_all;
  }
  D o[3];
  for (int a = 0; a < 3; ++a) {
    const D rg = add(add(mul(R[3 * a], g[0]), mul(R[3 * a + 1], g[1])), mul(R[3 * a + 2], g[2]));
    o[a] = add(add(k.pivot[a], rg), t[a]);
  }
  V::storeXYZ(q, o[0], o[1], o[2]);
}

template <int kStep, int kAxis>
void deformRange(const LaneFrame& f, const Consts& k, const double* rest, std::size_t begin,
                 std::size_t n, double* out) {
  D sv[27];
  const D* slot[27];
  for (int s = 0; s < 27; ++s) slot[s] = &k.consts[s];
  for (int j = 0; j < f.count; ++j) slot[f.sources[j].slot] = &sv[j];
  for (std::size_t i = 0; i < n; i += N)
    deformGroup<kStep, kAxis>(f, k, slot, sv, rest, begin + i, out + 3 * i);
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
