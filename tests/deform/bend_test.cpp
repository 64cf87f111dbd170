// The bend targets Ba(c) (Barr 1984): Blender's Simple Deform Bend closed form with and without
// limits, the full circle, the spine's length, closed form against quadrature and against an
// independent integration, the Jacobian against central differences, the zero-extent refusal,
// and the right-handed orientation of all six axis pairs against the R targets.
#include "deform/bend.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "deform/combine.h"
#include "support/curves.h"
#include "support/reference.h"

namespace fcd {
namespace {

using test::degrees;
constexpr double kPi = std::numbers::pi;

// One key per curve, at frames 1, 11, 21, ...
Channel channel(std::vector<FactorCurve> curves) {
  Channel c;
  for (size_t i = 0; i < curves.size(); ++i)
    c.keys.push_back({1.0 + 10.0 * static_cast<double>(i), std::move(curves[i])});
  return c;
}

const KeyBlend kFirstKey = KeyBlend::single(0, 1.0);

DomainMap domain(Vec3 origin, Vec3 extent, Vec3 pivot_q, double angle_scale = 1.0) {
  DomainMap m;
  m.origin = origin;
  m.extent = extent;
  for (int a = 0; a < 3; ++a) {
    m.inv_extent[a] = extent[a] == 0 ? 0.0 : 1.0 / extent[a];
    m.pivot[a] = origin[a] + pivot_q[a] * extent[a];
  }
  m.angle_scale = angle_scale;
  return m;
}

// A point at normalised coordinates |q| (beyond [0, 1] where asked).
Vec3 at(const DomainMap& m, Vec3 q) {
  return {m.origin.x + q.x * m.extent.x, m.origin.y + q.y * m.extent.y,
          m.origin.z + q.z * m.extent.z};
}

void expectNear(Vec3 a, Vec3 b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

std::string pointName(Vec3 q) {
  return "q = (" + std::to_string(q.x) + ", " + std::to_string(q.y) + ", " + std::to_string(q.z) +
         ")";
}

// The six pairs (axis, coord) and where a positive θ increasing along +e_c curls the +e_c end:
// e_a × e_c, written out.
struct Pair {
  int axis, coord;
  Vec3 curl;
};
const Pair kPairs[] = {{2, 0, {0, 1, 0}},  {2, 1, {-1, 0, 0}}, {0, 1, {0, 0, 1}},
                       {0, 2, {0, -1, 0}}, {1, 2, {1, 0, 0}},  {1, 0, {0, 0, -1}}};

std::string pairName(const Pair& p) {
  return bendTargetName(p.axis, p.coord);
}

// Blender's Simple Deform Bend about the Z axis, in the origin's space (MOD_simpledeform.cc):
// θ = x·factor with x clamped to the limits, x' = (1/f − y) sin θ, y' = (y − 1/f) cos θ + 1/f,
// and the part beyond the limits (dcut) continued along (cos θ, sin θ).
Vec3 blenderBendZ(Vec3 p, double factor, double lower, double upper) {
  const double x = std::clamp(p.x, lower, upper), dcut = p.x - x;
  const double theta = x * factor, r = 1.0 / factor;
  return {(r - p.y) * std::sin(theta) + std::cos(theta) * dcut,
          (p.y - r) * std::cos(theta) + r + std::sin(theta) * dcut, p.z};
}

TEST(Bend, ConstantCurvatureIsBlendersCircularArc) {
  const Vec3 origin{-1, -0.5, 0.25}, extent{3, 1.2, 2};
  const double L = extent.x, turn = 2.5, factor = turn / L;  // radians over the domain
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double pivot_s : {0.0, 0.5, 0.8}) {
    const DomainMap map = domain(origin, extent, {pivot_s, 0.3, 0.6}, kPi / 180);
    // θ = factor · (x − pivot), in degrees, as three forms of the same line.
    const double t0 = -turn * pivot_s * 180 / kPi, t1 = turn * (1 - pivot_s) * 180 / kPi;
    const Channel values =
        channel({test::curve({.degree = 1, .values = {t0, 0.5 * (t0 + t1), t1}})});
    const Channel points = channel({test::curve(
        {.degree = 1, .abscissas = {0.0, 1.0}, .values = {t0, t1}, .weights = {0.2, 5.0}})});
    // Two keys blended half and half: (2θ − g) / 2 + g / 2.
    const Channel blended =
        channel({test::curve({.degree = 1, .values = {2 * t0 - 30, 2 * t1 + 50}}),
                 test::curve({.degree = 1, .values = {30, -50}})});
    const KeyBlend half = KeyBlend::pair(0, 1, 0.5, 0.5);
    const BendFrame frames[] = {BendFrame(2, 0, values, kFirstKey, map),
                                BendFrame(2, 0, points, kFirstKey, map),
                                BendFrame(2, 0, blended, half, map)};
    for (int k = 0; k < 200; ++k) {
      const Vec3 q{unit(rng), unit(rng), unit(rng)};
      const Vec3 p = at(map, q);
      const Vec3 expected = map.pivot + blenderBendZ(p - map.pivot, factor, -1e300, 1e300);
      for (int f = 0; f < 3; ++f)
        expectNear(
            frames[f].apply(p, nullptr), expected, 1e-12 * L,
            pointName(q) + " form " + std::to_string(f) + " pivot " + std::to_string(pivot_s));
    }
  }
}

TEST(Bend, FullTurnClosesTheSpineIntoACircle) {
  const Vec3 extent{2, 3, 5};
  // One span, and 64 spans of 1/64 turn each (small enough for the series form of sinc).
  std::vector<double> fine;
  for (int k = 0; k <= 64; ++k) fine.push_back(360.0 * k / 64);
  const Channel one = channel({test::curve({.degree = 1, .values = {0, 360}})}),
                many = channel({test::curve({.degree = 1, .values = fine})});
  for (const Channel* c : {&one, &many})
    for (const Pair& pair : kPairs) {
      const std::string what = pairName(pair) + (c == &one ? " one span" : " 64 spans");
      const double L = extent[pair.coord];
      const DomainMap map = domain({0.5, -1, 2}, extent, {0, 0, 0}, kPi / 180);
      const BendFrame bend(pair.axis, pair.coord, *c, kFirstKey, map);
      Vec3 end_q{0, 0, 0};
      end_q[pair.coord] = 1;
      expectNear(bend.apply(at(map, end_q), nullptr), map.pivot, 1e-12 * L, what);
      // The circle of circumference L through the pivot, its centre a radius along the curl.
      const double radius = L / (2 * kPi);
      const Vec3 centre = map.pivot + radius * pair.curl;
      for (int k = 0; k <= 40; ++k) {
        const double s = k / 40.0;
        Vec3 q{0, 0, 0};
        q[pair.coord] = s;
        const Vec3 p = bend.apply(at(map, q), nullptr);
        EXPECT_NEAR(length(p - centre), radius, 1e-12 * L) << what << " s " << s;
        // Turned by 2πs about the centre: s = 1/4 is a quarter of the way round.
        const Vec3 from_centre = p - centre;
        EXPECT_NEAR(dot(from_centre, -1.0 * pair.curl), radius * std::cos(2 * kPi * s), 1e-12 * L)
            << what << " s " << s;
      }
    }
}

// The summed chord lengths of the spine sampled at |n| + 1 points over s in [lo, hi].
double spineLength(const BendFrame& bend, const DomainMap& map, int coord, double lo, double hi,
                   int n) {
  double total = 0;
  Vec3 q = {0.3, 0.6, 0.45};  // the pivot's other coordinates: on the spine
  q[coord] = lo;
  Vec3 prev = bend.apply(at(map, q), nullptr);
  for (int k = 1; k <= n; ++k) {
    q[coord] = lo + (hi - lo) * k / n;
    const Vec3 p = bend.apply(at(map, q), nullptr);
    total += length(p - prev);
    prev = p;
  }
  return total;
}

TEST(Bend, SpineKeepsItsLengthForACubicBlend) {
  const Vec3 extent{1.5, 2, 4};
  const DomainMap map = domain({0, 0, -2}, extent, {0.3, 0.6, 0.45}, kPi / 180);
  Channel c = channel({test::curve({.degree = 3, .values = {0, 40, -30, 90, 120, 60}}),
                       test::curve({.degree = 3, .values = {10, -50, 80, 20, -40, 150}}),
                       test::curve({.degree = 3, .values = {0, 0, 0, 0}})});
  c.amplitude = 1.5;
  const KeyBlend blend = keyBlendAt(c, 7.5, {1, 48, 1});
  ASSERT_EQ(blend.key[1], 1);
  ASSERT_GT(blend.weight[0], 0);
  ASSERT_GT(blend.weight[1], 0);
  for (const Pair& pair : kPairs) {
    const double L = extent[pair.coord];
    const BendFrame bend(pair.axis, pair.coord, c, blend, map);
    // s from −0.25 to 1.25 in steps that land on 0 and 1, where the curvature jumps.
    const double coarse = spineLength(bend, map, pair.coord, -0.25, 1.25, 3000);
    const double fine = spineLength(bend, map, pair.coord, -0.25, 1.25, 6000);
    // Chords fall short by Σ κ² h³ / 24: an h² error, removed by Richardson extrapolation.
    EXPECT_LT(fine, 1.5 * L) << pairName(pair);
    EXPECT_NEAR(fine, 1.5 * L, 1e-6 * L) << pairName(pair);
    EXPECT_NEAR((4 * fine - coarse) / 3, 1.5 * L, 1e-11 * L) << pairName(pair);
  }
}

// Positions of |a| and |b| at random points in and beyond the domain agree to |tol|, plus
// |theta_noise| (radians) times the point's distance from the pivot and the spine's length.
void expectSameBend(const BendFrame& a, const BendFrame& b, const DomainMap& map, int coord,
                    double tol, double theta_noise, const std::string& what) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> wide(-0.3, 1.3);
  for (int k = 0; k < 300; ++k) {
    const Vec3 q{wide(rng), wide(rng), wide(rng)};
    const Vec3 p = at(map, q);
    const double noise = theta_noise * (length(p - map.pivot) + map.extent[coord]);
    expectNear(a.apply(p, nullptr), b.apply(p, nullptr), tol + noise, what + " " + pointName(q));
  }
}

TEST(Bend, QuadratureOfALinearAngleMatchesTheClosedForm) {
  const Vec3 extent{2, 1, 3};
  const DomainMap map = domain({0, 0, 0}, extent, {0.4, 0.5, 0.5}, kPi / 180);
  const double a = -100, b = 700;  // degrees: about two turns over the domain
  // Degree 2 over uneven knots, control values on the line at the Greville abscissas: the curve
  // is exactly θ = a + b s (linear precision), but not of degree 1.
  const std::vector<double> knots{0, 0, 0, 0.2, 0.45, 0.7, 1, 1, 1};
  std::vector<double> quadratic;
  for (int i = 0; i < 6; ++i) quadratic.push_back(a + b * 0.5 * (knots[i + 1] + knots[i + 2]));
  const Channel c2 = channel({test::curve({.degree = 2, .values = quadratic, .knots = knots})});
  const Channel c1 = channel({test::curve({.degree = 1, .values = {a, a + b}})});
  for (const Pair& pair : kPairs) {
    const BendFrame closed(pair.axis, pair.coord, c1, kFirstKey, map);
    const BendFrame quad(pair.axis, pair.coord, c2, kFirstKey, map);
    EXPECT_EQ(closed.spanCount(), 2u);  // [0, 1] and beyond
    EXPECT_GT(quad.spanCount(), 20u);   // sub-spans of at most half a radian
    expectSameBend(closed, quad, map, pair.coord, 1e-12 * extent[pair.coord], 0.0,
                   "values " + pairName(pair));
  }
  // A rational cubic points curve whose points lie on a line is that line: quadrature again,
  // against a degree-1 points curve over the same range. Its θ itself is only as exact as its
  // parameter solve, |s(t) − s| <= 1e-13 max(1, |s|) (FactorCurve::solveParameter): θ' × 1e-13,
  // 1.2e-12 rad here, which moves a point by that times its distance from the pivot.
  const double solve_noise = 1e-13 * degrees(b);
  const std::vector<double> xs{0.1, 0.3, 0.35, 0.6, 0.9};
  std::vector<double> ys;
  for (double x : xs) ys.push_back(a + b * x);
  const Channel p3 = channel(
      {test::curve({.degree = 3, .abscissas = xs, .values = ys, .weights = {1, 3, 0.5, 2, 1}})});
  const Channel p1 = channel(
      {test::curve({.degree = 1, .abscissas = {0.1, 0.9}, .values = {a + b * 0.1, a + b * 0.9}})});
  for (const Pair& pair : kPairs) {
    const BendFrame closed(pair.axis, pair.coord, p1, kFirstKey, map);
    const BendFrame quad(pair.axis, pair.coord, p3, kFirstKey, map);
    EXPECT_EQ(closed.spanCount(), 2u);
    EXPECT_GT(quad.spanCount(), 10u);
    expectSameBend(closed, quad, map, pair.coord, 1e-12 * extent[pair.coord], solve_noise,
                   "points " + pairName(pair));
  }
}

// ∫_{lo}^{hi} (cos θ, sin θ) by composite Simpson with Richardson extrapolation (an h^6 error).
Vec2 referenceIntegral(const std::vector<double>& bezier_radians, double lo, double hi) {
  auto simpson = [&](int n) {
    Vec2 sum{};
    const double h = (hi - lo) / n;
    for (int k = 0; k <= n; ++k) {
      const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      const double t = test::bernstein(bezier_radians, std::clamp(lo + h * k, 0.0, 1.0));
      sum.x += w * std::cos(t);
      sum.y += w * std::sin(t);
    }
    return Vec2{sum.x * h / 3, sum.y * h / 3};
  };
  const Vec2 c = simpson(2000), f = simpson(4000);
  return {(16 * f.x - c.x) / 15, (16 * f.y - c.y) / 15};
}

TEST(Bend, QuadratureOfACubicMatchesAnIndependentIntegration) {
  const std::vector<double> deg{0, 200, -150, 300};
  std::vector<double> rad;
  for (double d : deg) rad.push_back(degrees(d));
  const Vec3 extent{3, 1, 1};
  const DomainMap map = domain({0, 0, 0}, extent, {0.35, 0.5, 0.5}, kPi / 180);
  const Channel c = channel({test::curve({.degree = 3, .values = deg})});
  const BendFrame bend(2, 0, c, kFirstKey, map);  // Bz(u)
  const double L = extent.x;
  for (double s = 0.0; s <= 1.0; s += 0.05) {
    const double y = 0.2;  // off the spine: the section turns too
    const Vec3 p = at(map, {s, 0.5 + y, 0.7});
    const Vec2 integral = referenceIntegral(rad, 0.35, s);
    const double theta = test::bernstein(rad, s);
    const Vec3 expected{map.pivot.x + L * integral.x - std::sin(theta) * y,
                        map.pivot.y + L * integral.y + std::cos(theta) * y, p.z};
    expectNear(bend.apply(p, nullptr), expected, 1e-12 * L, "s " + std::to_string(s));
  }
}

TEST(Bend, AngleHoldsBeyondTheCurvesRange) {
  // Blender's limits: a points curve over [0.3, 0.7] with the pivot at 0.5 between them.
  const Vec3 extent{4, 1, 1};
  const double L = extent.x, factor = 3.0 / (0.4 * L);  // 3 rad between the limits
  const DomainMap map = domain({-2, 0, 0}, extent, {0.5, 0.4, 0.5});
  const Channel limited =
      channel({test::curve({.degree = 1, .abscissas = {0.3, 0.7}, .values = {-1.5, 1.5}})});
  const BendFrame bend(2, 0, limited, kFirstKey, map);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> wide(-0.4, 1.4), unit(0.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    const Vec3 q{wide(rng), unit(rng), unit(rng)};
    const Vec3 p = at(map, q);
    const Vec3 expected = map.pivot + blenderBendZ(p - map.pivot, factor, -0.2 * L, 0.2 * L);
    expectNear(bend.apply(p, nullptr), expected, 1e-12 * L, pointName(q));
  }
  // A cubic values curve beyond [0, 1]: straight on along the end tangent, sections unchanged.
  const std::vector<double> rad{0.5, -1.0, 2.0, 1.2};
  const Channel cubic = channel({test::curve({.degree = 3, .values = rad})});
  const BendFrame curl(1, 2, cubic, kFirstKey, map);  // By(w): turned in the (z, x) plane
  for (double end : {0.0, 1.0}) {
    const double theta = test::bernstein(rad, end);
    const Vec3 q_end{0.8, 0.3, end};
    const Vec3 at_end = curl.apply(at(map, q_end), nullptr);
    for (double beyond : {0.01, 0.3, 2.0}) {
      const double s = end == 0.0 ? -beyond : 1 + beyond;
      const Vec3 got = curl.apply(at(map, {0.8, 0.3, s}), nullptr);
      // R_y(θ) e_z = (sin θ, 0, cos θ).
      const double spine = map.extent.z;
      const Vec3 expected = at_end + (s - end) * spine * Vec3{std::sin(theta), 0, std::cos(theta)};
      expectNear(got, expected, 1e-12 * spine, "s " + std::to_string(s));
    }
  }
}

TEST(Bend, JacobianMatchesCentralDifferences) {
  const Vec3 extent{1.5, 2, 0.8};
  const DomainMap map = domain({-0.5, 0, 1}, extent, {0.3, 0.6, 0.45}, kPi / 180);
  // A linear key blended with a cubic one: cubic, so the blend must take the quadrature path;
  // the Jacobian's R_a(θ) e_c column checks that the integral follows θ.
  const Channel c = channel({test::curve({.degree = 1, .values = {0, 90, -60}}),
                             test::curve({.degree = 3, .values = {40, -20, 150, 10}})});
  const KeyBlend blend = KeyBlend::pair(0, 1, 0.7, 0.6);
  // A degree-1 values curve with unequal weights: rational, so not linear in s.
  const Channel rational =
      channel({test::curve({.degree = 1, .values = {-30, 80, 20}, .weights = {1, 4, 0.5}})});
  // And a rational cubic points curve alone, integrated over its own parameter.
  const Channel points = channel({test::curve({.degree = 3,
                                               .abscissas = {0.05, 0.2, 0.5, 0.6, 0.95},
                                               .values = {-20, 60, 10, 120, 80},
                                               .weights = {1, 2, 0.5, 1, 3}})});
  Mat3 before;  // the Jacobian of the steps before, to chain with
  before.m = {{{1.1, 0.2, -0.1}, {0.05, 0.9, 0.3}, {-0.2, 0.1, 1.3}}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> wide(-0.2, 1.2);
  for (const Pair& pair : kPairs) {
    for (const BendFrame& bend : {BendFrame(pair.axis, pair.coord, c, blend, map),
                                  BendFrame(pair.axis, pair.coord, rational, kFirstKey, map),
                                  BendFrame(pair.axis, pair.coord, points, kFirstKey, map)})
      for (int k = 0; k < 40; ++k) {
        const Vec3 q{wide(rng), wide(rng), wide(rng)};
        // Not across the range ends, where the slope jumps.
        if (std::fabs(q[pair.coord]) < 1e-3 || std::fabs(q[pair.coord] - 1) < 1e-3 ||
            std::fabs(q[pair.coord] - 0.05) < 1e-3 || std::fabs(q[pair.coord] - 0.95) < 1e-3)
          continue;
        const Vec3 p = at(map, q);
        Mat3 jacobian = before;
        bend.apply(p, &jacobian);
        Mat3 fd;
        const double h = 1e-6;
        for (int b = 0; b < 3; ++b) {
          const Vec3 d =
              test::centralDifference([&](Vec3 x) { return bend.apply(x, nullptr); }, p, b, h);
          for (int a = 0; a < 3; ++a) fd.m[a][b] = d[a];
        }
        const Mat3 expected = fd * before;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(jacobian.m[i][j], expected.m[i][j],
                        1e-6 * std::max(1.0, std::fabs(expected.m[i][j])))
                << pairName(pair) << " " << pointName(q) << " [" << i << "][" << j << "]";
      }
  }
}

TEST(Bend, ZeroExtentSpineIsRefused) {
  const DomainMap map = domain({0, 0, 0}, {0, 1, 1}, {0.5, 0.5, 0.5});
  const Channel c = channel({test::curve({.degree = 1, .values = {0, 1}})});
  try {
    const BendFrame bend(2, 0, c, kFirstKey, map);
    FAIL() << "a spine of zero extent was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(std::string(e.what()),
              "Bz(u): the bend's spine axis x has zero extent in the domain; give the deformer a "
              "domain with extent along x");
  }
  // Flat across the spine is fine: the sections are flat, the spine is not.
  const BendFrame across(2, 1, c, kFirstKey, map);  // Bz(v)
  const Vec3 p{0, 0.7, 0.2};
  EXPECT_DOUBLE_EQ(across.apply(p, nullptr).z, 0.2);
}

TEST(Bend, AllSixPairsAreRightHandedLikeTheRTargets) {
  const Vec3 extent{2, 3, 1.5};
  const DomainMap map = domain({0, 0, 0}, extent, {0, 0, 0});
  for (const Pair& pair : kPairs) {
    // A small θ growing along +e_c from 0 at the pivot: the end at s = 1 moves by about
    // L ∫θ = L · 0.005 along e_a × e_c, and back along e_c by L ∫θ²/2, second order.
    const double L = extent[pair.coord];
    const Channel small = channel({test::curve({.degree = 1, .values = {0, 0.01}})});
    const BendFrame bend(pair.axis, pair.coord, small, kFirstKey, map);
    Vec3 q{0, 0, 0};
    q[pair.coord] = 1;
    const Vec3 straight = at(map, q);
    const Vec3 moved = bend.apply(straight, nullptr) - straight;
    EXPECT_NEAR(dot(moved, pair.curl), 0.005 * L, 1e-6 * L) << pairName(pair);
    EXPECT_NEAR(moved[pair.coord], -L * 0.0001 / 6, 1e-9 * L) << pairName(pair);
    EXPECT_EQ(moved[pair.axis], 0.0) << pairName(pair);

    // A constant θ bends nothing: it turns the whole mesh about the pivot like Ra(c).
    const Channel constant = channel({test::curve({.degree = 3, .values = {0.7, 0.7, 0.7, 0.7}})});
    const BendFrame turn(pair.axis, pair.coord, constant, kFirstKey, map);
    VertexFactors f;
    f.reset();
    f.value[Target{Op::Rotate, pair.axis, pair.coord}.index()] = 0.7;
    for (Vec3 p : {Vec3{0.3, 1, -0.4}, Vec3{1.7, -2, 0.9}, Vec3{-1, 0.5, 2}})
      expectNear(turn.apply(p, nullptr), deformVertex(map, p, f, nullptr), 1e-14,
                 pairName(pair) + " constant");
  }
}

TEST(Bend, VerticesDoNotDependOnEachOther) {
  // The per-frame tables alone decide a vertex: any order (or thread) gives the same bits.
  const DomainMap map = domain({0, 0, 0}, {2, 1, 3}, {0.4, 0.5, 0.5}, kPi / 180);
  const Channel c = channel({test::curve({.degree = 3, .values = {0, 200, -150, 300, 90}}),
                             test::curve({.degree = 1, .values = {30, -40, 70}})});
  const BendFrame bend(0, 2, c, KeyBlend::pair(0, 1, 0.4, 0.6), map);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> wide(-0.3, 1.3);
  std::vector<Vec3> points(500), forward(500);
  for (Vec3& p : points) p = at(map, {wide(rng), wide(rng), wide(rng)});
  for (size_t i = 0; i < points.size(); ++i) forward[i] = bend.apply(points[i], nullptr);
  const BendFrame again(0, 2, c, KeyBlend::pair(0, 1, 0.4, 0.6), map);
  for (size_t i = points.size(); i-- > 0;) {
    Mat3 jacobian = Mat3::identity();
    EXPECT_EQ(again.apply(points[i], &jacobian), forward[i]) << i;
  }
}

TEST(Bend, AngleTooFastToIntegrateIsRefused) {
  // Cubics turning by some 10^6 radians would need millions of half-radian sub-spans: refused
  // from the turn between its ends, or, where the ends agree, when the sub-spans run out.
  const DomainMap map = domain({0, 0, 0}, {1, 1, 1}, {0.5, 0.5, 0.5});
  for (const std::vector<double>& values :
       {std::vector<double>{0, 1, -1, 2}, std::vector<double>{0, 1, -1, 0}}) {
    Channel c = channel({test::curve({.degree = 3, .values = values})});
    c.amplitude = 1e6;
    try {
      const BendFrame bend(2, 0, c, KeyBlend::single(0, c.amplitude), map);
      FAIL() << "accepted with " << bend.spanCount() << " spans";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
      EXPECT_NE(std::string(e.what()).find("Bz(u): the bend's angle turns too fast"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace fcd
