#include "deform/combine.h"

#include <cmath>

namespace fcd {

namespace {

Mat3 axisRotation(int axis, double angle, Mat3* derivative) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 r = Mat3::identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane turned about |axis|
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

Vec3 deformVertex(const DomainMap& map, Vec3 p, const VertexFactors& f, Mat3* jacobian) {
  constexpr int kT = 0, kS = 9, kR = 18;
  double t[3], s[3], r[3];
  for (int a = 0; a < 3; ++a) {
    const int b = 3 * a;
    t[a] = (f.value[kT + b] + f.value[kT + b + 1]) + f.value[kT + b + 2];
    s[a] = (f.value[kS + b] * f.value[kS + b + 1]) * f.value[kS + b + 2];
    r[a] = ((f.value[kR + b] + f.value[kR + b + 1]) + f.value[kR + b + 2]) * map.angle_scale;
  }
  const Vec3 d = p - map.pivot;
  const Vec3 g{s[0] * d.x, s[1] * d.y, s[2] * d.z};
  Mat3 dR[3];
  const Mat3 R = rotationMatrix(r, map.rotation_order, jacobian ? dR : nullptr);
  const Vec3 out = (map.pivot + R * g) + Vec3{t[0], t[1], t[2]};
  if (!jacobian) return out;

  // Column b of J: ∂p'/∂p_b = R diag(s) e_b + (1/extent_b) ∂p'/∂q_b.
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
  return out;
}

}  // namespace fcd
