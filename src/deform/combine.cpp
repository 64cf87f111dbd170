#include "deform/combine.h"

#include <cmath>
#include <new>

#include "core/trig.h"

namespace fcd {

namespace {

// The rotation by angle (cos c, sin s) in the plane (i, j), and its derivative.
inline void fillPlaneRotation(int i, int j, double c, double s, Mat3& r, Mat3* derivative) {
  r = Mat3::identity();
  r.m[i][i] = c;
  r.m[i][j] = -s;
  r.m[j][i] = s;
  r.m[j][j] = c;
  if (derivative) {
    *derivative = Mat3{};
    derivative->m[i][i] = -s;
    derivative->m[i][j] = -c;
    derivative->m[j][i] = c;
    derivative->m[j][j] = -s;
  }
}

Mat3 axisRotation(int axis, double angle, Mat3* derivative) {
  Mat3 r;
  // The plane turned about |axis|.
  const SinCos sc = sinCos(angle);
  fillPlaneRotation((axis + 1) % 3, (axis + 2) % 3, sc.cos, sc.sin, r, derivative);
  return r;
}

}  // namespace

Mat3 rotationMatrix(const double r[3], const std::array<int, 3>& order, Mat3* partials) {
  Mat3 factor[3], dfactor[3];
  for (int k = 0; k < 3; ++k)
    factor[k] = axisRotation(order[k], r[order[k]], partials ? &dfactor[k] : nullptr);
  // Applied first is rightmost: R = F2 F1 F0.
  const Mat3 rot = factor[2] * (factor[1] * factor[0]);
  if (partials) {
    partials[order[0]] = factor[2] * (factor[1] * dfactor[0]);
    partials[order[1]] = factor[2] * (dfactor[1] * factor[0]);
    partials[order[2]] = dfactor[2] * (factor[1] * factor[0]);
  }
  return rot;
}

namespace {

constexpr int kT = 0, kS = 9, kR = 18;

// The summed translations, multiplied scales and summed angles (radians) of a vertex.
struct Factors {
  double t[3], s[3], r[3];
};

Factors combineFactors(const VertexFactors& f, double angle_scale) {
  Factors c;
  for (int a = 0; a < 3; ++a) {
    const int b = 3 * a;
    c.t[a] = (f.value[kT + b] + f.value[kT + b + 1]) + f.value[kT + b + 2];
    c.s[a] = (f.value[kS + b] * f.value[kS + b + 1]) * f.value[kS + b + 2];
    c.r[a] = ((f.value[kR + b] + f.value[kR + b + 1]) + f.value[kR + b + 2]) * angle_scale;
  }
  return c;
}

// Column b of J: ∂p'/∂p_b = R diag(s) e_b + (1/extent_b) ∂p'/∂q_b.
void jacobianColumns(const DomainMap& map, const VertexFactors& f, const double s[3], Vec3 d,
                     Vec3 g, const Mat3& R, const Mat3 dR[3], Mat3* jacobian) {
  Vec3 dRg[3];
  for (int a = 0; a < 3; ++a) dRg[a] = dR[a] * g;
  for (int b = 0; b < 3; ++b) {
    Vec3 dq{};  // ∂p'/∂q_b
    Vec3 dg{};  // ∂g/∂q_b = ∂s/∂q_b ⊙ d
    for (int a = 0; a < 3; ++a) {
      const int sa = kS + 3 * a;
      // ∂s_a/∂q_b: the slope of S_a(b) times the other two factors, in a fixed order.
      double others = 1.0;
      for (int c = 0; c < 3; ++c)
        if (c != b) others *= f.value[sa + c];
      dg[a] = f.slope[sa + b] * others * d[a];
      dq[a] += f.slope[kT + 3 * a + b];
    }
    dq = dq + R * dg;
    for (int a = 0; a < 3; ++a) dq = dq + (f.slope[kR + 3 * a + b] * map.angle_scale) * dRg[a];
    Vec3 e{};
    e[b] = s[b];
    const Vec3 col = R * e + map.inv_extent[b] * dq;
    for (int a = 0; a < 3; ++a) jacobian->m[a][b] = col[a];
  }
}

}  // namespace

Vec3 deformVertex(const DomainMap& map, Vec3 p, const VertexFactors& f, Mat3* jacobian) {
  const Factors c = combineFactors(f, map.angle_scale);
  const Vec3 d = p - map.pivot;
  const Vec3 g{c.s[0] * d.x, c.s[1] * d.y, c.s[2] * d.z};
  Mat3 dR[3];
  const Mat3 R = rotationMatrix(c.r, map.rotation_order, jacobian ? dR : nullptr);
  const Vec3 out = (map.pivot + R * g) + Vec3{c.t[0], c.t[1], c.t[2]};
  if (jacobian) jacobianColumns(map, f, c.s, d, g, R, dR, jacobian);
  return out;
}

CombinePlan makeCombinePlan(const DomainMap& map, const bool active[27]) {
  CombinePlan plan;
  const auto& order = map.rotation_order;
  for (int k = 0; k < 3; ++k) {
    const int b = kR + 3 * order[k];
    plan.turns[k] = active[b] || active[b + 1] || active[b + 2];
    // An axis without curves has angle ((0 + 0) + 0) * angle_scale = +0.
    if (!plan.turns[k]) plan.factor[k] = axisRotation(order[k], 0.0, &plan.dfactor[k]);
  }
  plan.first_two_constant = !plan.turns[0] && !plan.turns[1];
  if (plan.first_two_constant) {
    plan.f10 = plan.factor[1] * plan.factor[0];
    plan.f1d0 = plan.factor[1] * plan.dfactor[0];
    plan.d1f0 = plan.dfactor[1] * plan.factor[0];
  }
  plan.all_constant = plan.first_two_constant && !plan.turns[2];
  if (plan.turns[0] + plan.turns[1] + plan.turns[2] == 1)
    plan.single_turn = plan.turns[0] ? 0 : plan.turns[1] ? 1 : 2;
  if (plan.all_constant) {
    const double zero[3] = {0.0, 0.0, 0.0};
    plan.rot = rotationMatrix(zero, order, plan.partials);
  }
  return plan;
}

namespace {

// axisRotation with the axis known at compile time, so that the matrices stay in registers.
template <int kAxis>
void axisRotationFixed(double angle, Mat3& r, Mat3* derivative) {
  const SinCos sc = sinCos(angle);
  fillPlaneRotation((kAxis + 1) % 3, (kAxis + 2) % 3, sc.cos, sc.sin, r, derivative);
}

// The common case, one axis turning (a twist): only application step kStep, about axis kAxis,
// varies; the products are those of rotationMatrix, in the same order.
template <int kStep, int kAxis, bool kJacobian>
Vec3 deformOneTurn(const CombinePlan& plan, const DomainMap& map, Vec3 p, const VertexFactors& f,
                   Mat3* jacobian) {
  const Factors c = combineFactors(f, map.angle_scale);
  const Vec3 d = p - map.pivot;
  const Vec3 g{c.s[0] * d.x, c.s[1] * d.y, c.s[2] * d.z};
  Mat3 T, dT;
  axisRotationFixed<kAxis>(c.r[kAxis], T, kJacobian ? &dT : nullptr);
  const Mat3& F0 = kStep == 0 ? T : plan.factor[0];
  const Mat3& F1 = kStep == 1 ? T : plan.factor[1];
  const Mat3& F2 = kStep == 2 ? T : plan.factor[2];
  const Mat3 f10 = kStep == 2 ? plan.f10 : F1 * F0;
  const Mat3 R = F2 * f10;
  const Vec3 out = (map.pivot + R * g) + Vec3{c.t[0], c.t[1], c.t[2]};
  if constexpr (kJacobian) {
    const Mat3& dF0 = kStep == 0 ? dT : plan.dfactor[0];
    const Mat3& dF1 = kStep == 1 ? dT : plan.dfactor[1];
    const Mat3& dF2 = kStep == 2 ? dT : plan.dfactor[2];
    const auto& order = map.rotation_order;
    Mat3 dR[3];
    dR[order[0]] = F2 * (kStep == 2 ? plan.f1d0 : F1 * dF0);
    dR[order[1]] = F2 * (kStep == 2 ? plan.d1f0 : dF1 * F0);
    dR[order[2]] = dF2 * f10;
    jacobianColumns(map, f, c.s, d, g, R, dR, jacobian);
  }
  return out;
}

// Storage for a Mat3 that is not zeroed first: Mat3's default member initialiser would clear
// every matrix of the hot loop, and on this machine the compiler's `rep stos` for that cost
// more than the rotation itself.
union RawMat3 {
  RawMat3() {}
  Mat3 m;
  void set(const Mat3& v) { new (&m) Mat3(v); }
};

// Any number of turning axes, with the plan's constant factors reused.
Vec3 deformGeneral(const CombinePlan& plan, const DomainMap& map, Vec3 p, const VertexFactors& f,
                   Mat3* jacobian) {
  const Factors c = combineFactors(f, map.angle_scale);
  const Vec3 d = p - map.pivot;
  const Vec3 g{c.s[0] * d.x, c.s[1] * d.y, c.s[2] * d.z};
  const auto& order = map.rotation_order;
  if (plan.all_constant) {
    const Vec3 out = (map.pivot + plan.rot * g) + Vec3{c.t[0], c.t[1], c.t[2]};
    if (jacobian) jacobianColumns(map, f, c.s, d, g, plan.rot, plan.partials, jacobian);
    return out;
  }
  // The same products as rotationMatrix, R = F2 (F1 F0), with the constant ones reused.
  RawMat3 turned[3], dturned[3], R, dR[3];
  const Mat3* F[3];
  const Mat3* dF[3];
  for (int k = 0; k < 3; ++k) {
    if (plan.turns[k]) {
      if (jacobian) {
        Mat3 dk;
        turned[k].set(axisRotation(order[k], c.r[order[k]], &dk));
        dturned[k].set(dk);
      } else {
        turned[k].set(axisRotation(order[k], c.r[order[k]], nullptr));
      }
      F[k] = &turned[k].m;
      dF[k] = &dturned[k].m;
    } else {
      F[k] = &plan.factor[k];
      dF[k] = &plan.dfactor[k];
    }
  }
  RawMat3 f10;
  f10.set(plan.first_two_constant ? plan.f10 : *F[1] * *F[0]);
  R.set(*F[2] * f10.m);
  const Vec3 out = (map.pivot + R.m * g) + Vec3{c.t[0], c.t[1], c.t[2]};
  if (!jacobian) return out;
  dR[order[0]].set(*F[2] * (plan.first_two_constant ? plan.f1d0 : *F[1] * *dF[0]));
  dR[order[1]].set(*F[2] * (plan.first_two_constant ? plan.d1f0 : *dF[1] * *F[0]));
  dR[order[2]].set(*dF[2] * f10.m);
  const Mat3 partials[3] = {dR[0].m, dR[1].m, dR[2].m};
  jacobianColumns(map, f, c.s, d, g, R.m, partials, jacobian);
  return out;
}

// flatten: the whole per-vertex computation (matrix products, factor sums) inlined into the
// loop; called out of line they cost more than the arithmetic.
template <int kStep, int kAxis, bool kJacobian>
[[gnu::flatten]] void oneTurnBatch(const CombinePlan& plan, const DomainMap& map, const Vec3* p,
                                   const VertexFactors* f, std::size_t n, Vec3* out,
                                   Mat3* jacobians) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] = deformOneTurn<kStep, kAxis, kJacobian>(plan, map, p[i], f[i],
                                                    kJacobian ? jacobians + i : nullptr);
}

template <bool kJacobian>
void oneTurnBatchAt(const CombinePlan& plan, const DomainMap& map, const Vec3* p,
                    const VertexFactors* f, std::size_t n, Vec3* out, Mat3* jacobians) {
  // Which step and axis turn is fixed for the whole frame: chosen once, not per vertex.
  using Batch = void (*)(const CombinePlan&, const DomainMap&, const Vec3*, const VertexFactors*,
                         std::size_t, Vec3*, Mat3*);
  static constexpr Batch kBatches[3][3] = {
      {oneTurnBatch<0, 0, kJacobian>, oneTurnBatch<0, 1, kJacobian>, oneTurnBatch<0, 2, kJacobian>},
      {oneTurnBatch<1, 0, kJacobian>, oneTurnBatch<1, 1, kJacobian>, oneTurnBatch<1, 2, kJacobian>},
      {oneTurnBatch<2, 0, kJacobian>, oneTurnBatch<2, 1, kJacobian>,
       oneTurnBatch<2, 2, kJacobian>}};
  const int step = plan.single_turn;
  kBatches[step][map.rotation_order[step]](plan, map, p, f, n, out, jacobians);
}

[[gnu::flatten]] void generalBatch(const CombinePlan& plan, const DomainMap& map, const Vec3* p,
                                   const VertexFactors* f, std::size_t n, Vec3* out,
                                   Mat3* jacobians) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] = deformGeneral(plan, map, p[i], f[i], jacobians ? jacobians + i : nullptr);
}

}  // namespace

void deformVerticesPlanned(const CombinePlan& plan, const DomainMap& map, const Vec3* p,
                           const VertexFactors* f, std::size_t n, Vec3* out, Mat3* jacobians) {
  if (plan.single_turn >= 0) {
    if (jacobians)
      oneTurnBatchAt<true>(plan, map, p, f, n, out, jacobians);
    else
      oneTurnBatchAt<false>(plan, map, p, f, n, out, nullptr);
    return;
  }
  generalBatch(plan, map, p, f, n, out, jacobians);
}

}  // namespace fcd
