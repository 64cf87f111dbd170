// The per-vertex combination p' = c + R(r)(s ⊙ (p − c)) + t: rotation orders against explicit
// matrix products, translation sums, scale products and the pivot, with values set by hand.
#include "deform/combine.h"

#include <gtest/gtest.h>

#include "support/reference.h"

namespace fcd {
namespace {

using test::refRotX;
using test::refRotY;
using test::refRotZ;

void expectNear(const Mat3& a, const Mat3& b, double tol, const std::string& what) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a.m[i][j], b.m[i][j], tol) << what << " [" << i << "][" << j << "]";
}

void expectNear(Vec3 a, Vec3 b, double tol, const std::string& what = "") {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

Mat3 elementary(int axis, double angle) {
  return axis == 0 ? refRotX(angle) : axis == 1 ? refRotY(angle) : refRotZ(angle);
}

const std::array<int, 3> kOrders[] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                      {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

TEST(Combine, DefaultOrderIsRzRyRx) {
  const double r[3] = {0.3, -0.7, 1.1};
  expectNear(rotationMatrix(r, {0, 1, 2}, nullptr), refRotZ(1.1) * (refRotY(-0.7) * refRotX(0.3)),
             1e-15, "xyz");
  // A quarter turn about z takes x to y (right-handed).
  const double q[3] = {0, 0, std::numbers::pi / 2};
  expectNear(rotationMatrix(q, {0, 1, 2}, nullptr) * Vec3{1, 0, 0}, {0, 1, 0}, 1e-15);
}

TEST(Combine, AllSixRotationOrdersAreExplicitMatrixProducts) {
  const double r[3] = {0.3, -0.7, 1.1};
  for (const auto& o : kOrders) {
    // The first-named axis applies first, so its matrix is rightmost.
    const Mat3 expected =
        elementary(o[2], r[o[2]]) * (elementary(o[1], r[o[1]]) * elementary(o[0], r[o[0]]));
    const std::string name{"xyz"[o[0]], "xyz"[o[1]], "xyz"[o[2]]};
    expectNear(rotationMatrix(r, o, nullptr), expected, 1e-15, name);
  }
  // The orders really differ.
  const Mat3 a = rotationMatrix(r, kOrders[0], nullptr), b = rotationMatrix(r, kOrders[5], nullptr);
  EXPECT_GT(std::fabs(a.m[0][1] - b.m[0][1]), 0.1);
}

TEST(Combine, RotationPartialsMatchFiniteDifferences) {
  const double r[3] = {0.3, -0.7, 1.1}, h = 1e-6;
  for (const auto& o : kOrders) {
    Mat3 partials[3];
    rotationMatrix(r, o, partials);
    for (int a = 0; a < 3; ++a) {
      double rp[3] = {r[0], r[1], r[2]}, rm[3] = {r[0], r[1], r[2]};
      rp[a] += h;
      rm[a] -= h;
      const Mat3 p = rotationMatrix(rp, o, nullptr), m = rotationMatrix(rm, o, nullptr);
      Mat3 fd;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) fd.m[i][j] = (p.m[i][j] - m.m[i][j]) / (2 * h);
      expectNear(partials[a], fd, 1e-9, "d/dr" + std::string(1, "xyz"[a]));
    }
  }
}

DomainMap unitMap(Vec3 origin, Vec3 extent, Vec3 pivot_q) {
  DomainMap m;
  m.origin = origin;
  m.extent = extent;
  for (int a = 0; a < 3; ++a) {
    m.inv_extent[a] = 1.0 / extent[a];
    m.pivot[a] = origin[a] + pivot_q[a] * extent[a];
  }
  m.angle_scale = 1.0;
  return m;
}

int slot(const char* target) {
  return parseTarget(target)->index();
}

TEST(Combine, TranslationsSumScalesMultiplyAboutThePivot) {
  const DomainMap map = unitMap({-1, 0, 2}, {2, 4, 1}, {0.25, 0.5, 0});
  const Vec3 c = map.pivot;  // (-0.5, 2, 2)
  VertexFactors f;
  f.reset();
  f.value[slot("Tx(u)")] = 0.1;
  f.value[slot("Tx(v)")] = 0.2;
  f.value[slot("Tx(w)")] = 0.4;
  f.value[slot("Tz(v)")] = -3;
  f.value[slot("Sy(u)")] = 2;
  f.value[slot("Sy(v)")] = 3;
  f.value[slot("Sy(w)")] = 0.5;
  f.value[slot("Sz(w)")] = 4;
  const Vec3 p{0.5, 3, 2.5};
  const Vec3 got = deformVertex(map, p, f, nullptr);
  EXPECT_NEAR(got.x, p.x + 0.7, 1e-15);
  EXPECT_NEAR(got.y, c.y + 2 * 3 * 0.5 * (p.y - c.y), 1e-15);
  EXPECT_NEAR(got.z, c.z + 4 * (p.z - c.z) - 3, 1e-15);
}

TEST(Combine, FullFormulaWithRotationScaleAndTranslation) {
  const DomainMap base = unitMap({0, 0, 0}, {1, 2, 3}, {0.5, -1, 2});
  VertexFactors f;
  f.reset();
  f.value[slot("Rx(u)")] = 0.2;
  f.value[slot("Rx(w)")] = 0.1;
  f.value[slot("Ry(v)")] = -0.4;
  f.value[slot("Rz(w)")] = 0.9;
  f.value[slot("Sx(u)")] = 1.5;
  f.value[slot("Sz(v)")] = 0.7;
  f.value[slot("Ty(u)")] = 0.25;
  const Vec3 p{0.3, 1.1, 2.2};
  for (const auto& o : kOrders) {
    DomainMap map = base;
    map.rotation_order = o;
    const double r[3] = {0.3, -0.4, 0.9};
    const Mat3 R =
        elementary(o[2], r[o[2]]) * (elementary(o[1], r[o[1]]) * elementary(o[0], r[o[0]]));
    const Vec3 c = map.pivot, d = p - c;
    const Vec3 expected = (c + R * Vec3{1.5 * d.x, d.y, 0.7 * d.z}) + Vec3{0, 0.25, 0};
    expectNear(deformVertex(map, p, f, nullptr), expected, 1e-14);
  }
  // Degrees: angle_scale converts the summed curve values.
  DomainMap deg = base;
  deg.angle_scale = std::numbers::pi / 180;
  VertexFactors g;
  g.reset();
  g.value[slot("Rz(u)")] = 30;
  g.value[slot("Rz(v)")] = 60;
  const Vec3 c = deg.pivot, q{1, 0, 0};
  expectNear(deformVertex(deg, q, g, nullptr), c + refRotZ(std::numbers::pi / 2) * (q - c), 1e-14);
}

}  // namespace
}  // namespace fcd
