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

inline void deformLanes(const LaneFrame& f, const double* rest, std::size_t begin, std::size_t n,
                        double* out) {
  // Broadcast once per call: the constant slots, weights, pivot and matrices.
  D consts[27];
  for (int s = 0; s < 27; ++s) consts[s] = set1(f.consts[s]);
  D weight[27][4], bias[27];
  for (int j = 0; j < f.count; ++j) {
    for (int t = 0; t < 4; ++t) weight[j][t] = set1(f.sources[j].weight[t]);
    bias[j] = set1(f.sources[j].bias);
  }
  const D pivot[3] = {set1(f.pivot[0]), set1(f.pivot[1]), set1(f.pivot[2])};
  const D angle_scale = set1(f.angle_scale);
  D factor[3][9], f10[9], rot[9], ident[9];
  for (int e = 0; e < 9; ++e) {
    for (int k = 0; k < 3; ++k) factor[k][e] = set1(f.factor[k][e]);
    f10[e] = set1(f.f10[e]);
    rot[e] = set1(f.rot[e]);
    ident[e] = set1(e % 4 == 0 ? 1.0 : 0.0);
  }
  const int step = f.step, axis = f.axis;
  const int pi = (axis + 1) % 3, pj = (axis + 2) % 3;  // the plane turned about |axis|
  for (std::size_t i = 0; i < n; i += N) {
    const std::size_t v = begin + i;
    D val[27];
    for (int s = 0; s < 27; ++s) val[s] = consts[s];
    for (int j = 0; j < f.count; ++j) {
      const LaneFrame::Source& src = f.sources[j];
      D a = mul(weight[j][0], V::load(src.table[0] + v));
      if (src.terms > 1) a = add(a, mul(weight[j][1], V::load(src.table[1] + v)));
      if (src.terms > 2) a = add(a, mul(weight[j][2], V::load(src.table[2] + v)));
      if (src.terms > 3) a = add(a, mul(weight[j][3], V::load(src.table[3] + v)));
      if (src.bias != 0.0) a = add(bias[j], a);
      val[src.slot] = a;
    }
    // combineFactors: t, s by axis; r only for the turning axis (the others are not read).
    D t[3], s[3];
    for (int a = 0; a < 3; ++a) {
      t[a] = add(add(val[3 * a], val[3 * a + 1]), val[3 * a + 2]);
      s[a] = mul(mul(val[9 + 3 * a], val[9 + 3 * a + 1]), val[9 + 3 * a + 2]);
    }
    const double* p = rest + 3 * v;
    const D g[3] = {mul(s[0], sub(V::loadStrided3(p), pivot[0])),
                    mul(s[1], sub(V::loadStrided3(p + 1), pivot[1])),
                    mul(s[2], sub(V::loadStrided3(p + 2), pivot[2]))};
    D turned[9], r10[9], r_all[9];
    const D* R = rot;
    if (step >= 0) {
      const int b = 18 + 3 * axis;
      const D angle = mul(add(add(val[b], val[b + 1]), val[b + 2]), angle_scale);
      D sn, cs;
      sinCosV(angle, sn, cs);
      for (int e = 0; e < 9; ++e) turned[e] = ident[e];
      turned[3 * pi + pi] = cs;
      turned[3 * pi + pj] = V::neg(sn);
      turned[3 * pj + pi] = sn;
      turned[3 * pj + pj] = cs;
      const D* F0 = step == 0 ? turned : factor[0];
      const D* F1 = step == 1 ? turned : factor[1];
      const D* F2 = step == 2 ? turned : factor[2];
      const D* F10 = f10;
      if (step != 2) {
        mul3(F1, F0, r10);
        F10 = r10;
      }
      mul3(F2, F10, r_all);
      R = r_all;
    }
    D o[3];
    for (int a = 0; a < 3; ++a) {
      const D rg = add(add(mul(R[3 * a], g[0]), mul(R[3 * a + 1], g[1])), mul(R[3 * a + 2], g[2]));
      o[a] = add(add(pivot[a], rg), t[a]);
    }
    double* q = out + 3 * i;
    V::storeStrided3(q, o[0]);
    V::storeStrided3(q + 1, o[1]);
    V::storeStrided3(q + 2, o[2]);
  }
}

}  // namespace FCD_LANES_NS
}  // namespace fcd::kernel_detail
