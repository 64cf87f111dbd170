// Factor curves in both forms against the direct rational formula (Cox-de Boor written out in
// the test), closed forms (a rational quadratic, a circular arc), and finite differences.
#include "nurbs/factor_curve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/error.h"
#include "support/curves.h"
#include "support/reference.h"

namespace fcd {
namespace {

using test::refRational;

Error buildError(const CurveSpec& spec) {
  try {
    FactorCurve::build(spec, "t.json: /channels/0/keys/1/curve");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "curve accepted";
  return Error(ErrorKind::Usage, "", "");
}

TEST(FactorCurve, ValuesFormIsTheRationalFormula) {
  const std::vector<double> f{1.0, 1.5, 0.6, 1.2, 1.0, -0.3}, w{1.0, 2.0, 0.5, 2.0, 1.0, 3.0};
  const std::vector<double> k{0, 0, 0, 0, 0.3, 0.35, 1, 1, 1, 1};
  const FactorCurve c = test::curve({.degree = 3, .values = f, .weights = w, .knots = k});
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0;
    EXPECT_NEAR(c.evaluate(s).value, refRational(f, w, 3, k, s), 1e-13) << "s=" << s;
  }
  // Default knots and weights: uniform clamped, all 1.
  const FactorCurve d = test::curve({.degree = 2, .values = f});
  const auto uk = test::refUniformKnots(6, 2);
  for (int i = 0; i <= 50; ++i)
    EXPECT_NEAR(d.evaluate(i / 50.0).value,
                refRational(f, std::vector<double>(6, 1.0), 2, uk, i / 50.0), 1e-13);
}

TEST(FactorCurve, RationalQuadraticClosedForm) {
  // N = Bernstein for 3 points: f(s) = 2ws(1-s) / ((1-s)^2 + 2ws(1-s) + s^2).
  for (double w : {0.2, 1.0, 4.0}) {
    const FactorCurve c = test::curve({.degree = 2, .values = {0, 1, 0}, .weights = {1, w, 1}});
    for (int i = 0; i <= 20; ++i) {
      const double s = i / 20.0, a = 1 - s;
      const double den = a * a + 2 * w * s * a + s * s;
      const double f = 2 * w * s * a / den;
      const double df =
          (2 * w * (1 - 2 * s) * den - 2 * w * s * a * (-2 * a + 2 * w * (1 - 2 * s) + 2 * s)) /
          (den * den);
      EXPECT_NEAR(c.evaluate(s).value, f, 1e-15) << "w=" << w << " s=" << s;
      EXPECT_NEAR(c.evaluate(s).slope, df, 1e-12) << "w=" << w << " s=" << s;
    }
  }
}

TEST(FactorCurve, PointsFormCircularArc) {
  // The rational quadratic with weights 1, cos(45°), 1 is exactly the circle: the arc of the
  // unit circle from 135° to 45° is f(s) = sqrt(1 - s^2), slope -s / sqrt(1 - s^2).
  const double r = std::sqrt(0.5);
  const FactorCurve c = test::curve(
      {.degree = 2, .abscissas = {-r, 0, r}, .values = {r, 2 * r, r}, .weights = {1, r, 1}});
  for (int i = 0; i <= 64; ++i) {
    const double s = -r + 2 * r * i / 64.0;
    const CurveSample got = c.evaluate(s);
    // The solve is good to ~1e-13 in s; f follows with the slope (below 1 here).
    EXPECT_NEAR(got.value, std::sqrt(1 - s * s), 2e-13) << "s=" << s;
    EXPECT_NEAR(got.slope, -s / std::sqrt(1 - s * s), 1e-11) << "s=" << s;
  }
}

TEST(FactorCurve, EndInterpolationBothForms) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> val(-3, 3), wt(0.1, 5);
  for (int p = 1; p <= 5; ++p)
    for (int count = p + 1; count <= p + 4; ++count) {
      std::vector<double> f(count), w(count), x(count);
      for (int i = 0; i < count; ++i) {
        f[i] = val(rng);
        w[i] = wt(rng);
        x[i] = (i == 0 ? -1.0 : x[i - 1]) + wt(rng);
      }
      const FactorCurve v = test::curve({.degree = p, .values = f, .weights = w});
      EXPECT_NEAR(v.evaluate(0).value, f.front(), 1e-14);
      EXPECT_NEAR(v.evaluate(1).value, f.back(), 1e-14);
      const FactorCurve q = test::curve({.degree = p, .abscissas = x, .values = f, .weights = w});
      EXPECT_NEAR(q.evaluate(x.front()).value, f.front(), 1e-14);
      EXPECT_NEAR(q.evaluate(x.back()).value, f.back(), 1e-14);
      EXPECT_EQ(q.rangeMin(), x.front());
      EXPECT_EQ(q.rangeMax(), x.back());
    }
}

// Linear interpolation of the polyline (xs, fs) at x.
double polyline(const std::vector<double>& xs, const std::vector<double>& fs, double x) {
  size_t i = 1;
  while (i + 1 < xs.size() && x > xs[i]) ++i;
  return fs[i - 1] + (fs[i] - fs[i - 1]) * (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
}

TEST(FactorCurve, DegreeOneReproducesItsPolyline) {
  const std::vector<double> f{0, 2, -1, 3};
  const FactorCurve v =
      test::curve({.degree = 1, .values = f});  // control values at 0, 1/3, 2/3, 1
  const std::vector<double> xs{0, 1.0 / 3, 2.0 / 3, 1};
  for (int i = 0; i <= 90; ++i)
    EXPECT_NEAR(v.evaluate(i / 90.0).value, polyline(xs, f, i / 90.0), 1e-14);
  EXPECT_NEAR(v.evaluate(0.5).slope, -9.0, 1e-12);

  // Points form, uneven abscissas, with and without weights: a rational degree-1 curve runs
  // along the same segments, only at another speed.
  const std::vector<double> px{-1, -0.2, 0.1, 2.5, 3}, pf{1, 0, 4, 4, -2};
  for (const auto& w : {std::vector<double>{}, std::vector<double>{1, 5, 0.2, 2, 1}}) {
    const FactorCurve q = test::curve({.degree = 1, .abscissas = px, .values = pf, .weights = w});
    for (int i = 0; i <= 200; ++i) {
      const double x = -1 + 4.0 * i / 200.0;
      // Steepest segment: slope 40/3, times the solve's ~1e-13 tolerance in s.
      EXPECT_NEAR(q.evaluate(x).value, polyline(px, pf, x), 2e-11) << "x=" << x;
    }
    EXPECT_NEAR(q.evaluate(-0.6).slope, -1.0 / 0.8, 1e-10);
  }
}

TEST(FactorCurve, SlopeMatchesFiniteDifferences) {
  const FactorCurve v = test::curve({.degree = 3,
                                     .values = {1.0, 1.5, 0.6, 1.2, 1.0},
                                     .weights = {1.0, 2.0, 0.5, 2.0, 1.0},
                                     .knots = {0, 0, 0, 0, 0.3, 1, 1, 1, 1}});
  const FactorCurve q = test::curve({.degree = 2,
                                     .abscissas = {0.0, 0.2, 0.5, 0.8, 1.0},
                                     .values = {0.0, 0.25, -0.1, 0.2, 0.0},
                                     .weights = {1.0, 3.0, 1.0, 0.25, 1.0},
                                     .knots = {0, 0, 0.4, 0.6, 1, 1}});
  const FactorCurve h = test::curve({.degree = 4,
                                     .abscissas = {-2, 1, 1.5, 4, 9, 10},
                                     .values = {0, 3, -1, 2, 2, 0},
                                     .weights = {1, 0.3, 2, 1, 4, 1}});
  const double eps = 1e-6;
  for (const FactorCurve* c : {&v, &q, &h}) {
    const double lo = c->rangeMin(), hi = c->rangeMax();
    for (int i = 1; i < 50; ++i) {
      const double s = lo + (hi - lo) * (i + 0.41) / 50.0;
      if (s + eps >= hi) continue;
      const double fd = (c->evaluate(s + eps).value - c->evaluate(s - eps).value) / (2 * eps);
      EXPECT_NEAR(c->evaluate(s).slope, fd, 1e-6 * (1 + std::fabs(fd))) << "s=" << s;
    }
  }
}

TEST(FactorCurve, FullAndShortKnotFormsGiveTheSameCurve) {
  const std::vector<double> x{0.0, 0.2, 0.5, 0.8, 1.0}, f{0.0, 0.25, -0.1, 0.2, 0.0},
      w{1.0, 3.0, 1.0, 0.25, 1.0};
  const FactorCurve full = test::curve({.degree = 2,
                                        .abscissas = x,
                                        .values = f,
                                        .weights = w,
                                        .knots = {0, 0, 0, 0.4, 0.6, 1, 1, 1}});
  const FactorCurve brief = test::curve(
      {.degree = 2, .abscissas = x, .values = f, .weights = w, .knots = {0, 0, 0.4, 0.6, 1, 1}});
  const FactorCurve vfull =
      test::curve({.degree = 3, .values = f, .knots = {0, 0, 0, 0, 0.3, 1, 1, 1, 1}});
  const FactorCurve vbrief =
      test::curve({.degree = 3, .values = f, .knots = {0, 0, 0, 0.3, 1, 1, 1}});
  EXPECT_EQ(full.knots(), brief.knots());
  for (int i = -5; i <= 105; ++i) {
    const double s = i / 100.0;
    EXPECT_EQ(full.evaluate(s).value, brief.evaluate(s).value);
    EXPECT_EQ(full.evaluate(s).slope, brief.evaluate(s).slope);
    EXPECT_EQ(vfull.evaluate(s).value, vbrief.evaluate(s).value);
  }
}

TEST(FactorCurve, ParameterSolveIsAccurateTo1e12) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> gap(0.01, 3), wt(0.001, 1000), val(-1, 1), u(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const int p = 1 + trial % 5, count = p + 1 + trial % 7;
    const double origin = trial % 2 ? 1.0 : -500.0;  // frame-number-like abscissas too
    std::vector<double> x(count), f(count), w(count);
    for (int i = 0; i < count; ++i) {
      x[i] = (i == 0 ? origin : x[i - 1]) + gap(rng) * (trial % 3 ? 1 : 100);
      f[i] = val(rng);
      w[i] = wt(rng);
    }
    const FactorCurve c = test::curve({.degree = p, .abscissas = x, .values = f, .weights = w});
    for (int i = 0; i < 200; ++i) {
      double s = x.front() + (x.back() - x.front()) * u(rng);
      if (i == 0) s = std::nextafter(x.front(), x.back());
      if (i == 1) s = std::nextafter(x.back(), x.front());
      const double t = c.solveParameter(s);
      ASSERT_GE(t, c.knots().front());
      ASSERT_LE(t, c.knots().back());
      const double err = std::fabs(c.atParameter(t).s - s);
      EXPECT_LE(err, 1e-12 * std::max(1.0, std::fabs(s)))
          << "trial " << trial << " p=" << p << " s=" << s;
    }
  }
}

TEST(FactorCurve, ParameterSolveWithRepeatedKnotsAndExtremeWeights) {
  // Interior knots of multiplicity p make s(t) only C0 there; Newton must not be trusted blindly.
  const std::vector<double> x{0, 1e-8, 0.5, 0.5 + 1e-8, 0.9, 1}, f{0, 1, 2, 3, 4, 5};
  const std::vector<double> w{1, 1e4, 1e-4, 1e3, 1e-3, 1};
  const std::pair<int, std::vector<double>> cases[] = {
      {2, {0, 0, 0, 0.2, 0.2, 0.7, 1, 1, 1}},
      {3, {0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1}},
      {5, {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1}},
  };
  for (const auto& [p, k] : cases) {
    const FactorCurve c =
        test::curve({.degree = p, .abscissas = x, .values = f, .weights = w, .knots = k});
    for (int i = 0; i <= 2000; ++i) {
      const double s = i / 2000.0;
      const double t = c.solveParameter(s);
      // Where s(t) is steeper than 1e-12 per double step (ds/dt ~ 5e8 here), the best answer
      // is the double t whose neighbours bracket s.
      const double lo = c.atParameter(std::nextafter(t, -1.0)).s;
      const double hi = c.atParameter(std::nextafter(t, 2.0)).s;
      const bool bracketed = lo <= s && s <= hi;
      EXPECT_TRUE(std::fabs(c.atParameter(t).s - s) <= 1e-12 || bracketed)
          << "p=" << p << " s=" << s << " t=" << t;
    }
  }
}

TEST(FactorCurve, PointsFormMatchesBisectionReference) {
  const std::vector<double> x{0.0, 0.2, 0.5, 0.8, 1.0}, f{0.0, 0.25, -0.1, 0.2, 0.0},
      w{1.0, 3.0, 1.0, 0.25, 1.0}, k{0, 0, 0, 0.4, 0.6, 1, 1, 1};
  const FactorCurve c =
      test::curve({.degree = 2, .abscissas = x, .values = f, .weights = w, .knots = k});
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0;
    EXPECT_NEAR(c.evaluate(s).value, test::refPointsCurve(x, f, w, 2, k, s), 1e-12);
  }
}

// The slow reference: bisection of the computed s(t) down to adjacent doubles, from the whole
// knot range. Returns the bracket [lo, hi] with s(lo) < s <= s(hi) (as computed).
std::pair<double, double> bisectToAdjacentDoubles(const FactorCurve& c, double s) {
  double lo = c.knots().front(), hi = c.knots().back();
  for (;;) {
    const double mid = lo + 0.5 * (hi - lo);
    if (!(mid > lo && mid < hi)) return {lo, hi};
    (c.atParameter(mid).s < s ? lo : hi) = mid;
  }
}

// Random points curves: degrees 1 to 5, weights over six decades, abscissa gaps from 2e-9 of
// the extent (near the kMinRelativeSpacing limit) up, random interior knots.
FactorCurve randomPointsCurve(std::mt19937& rng, int p) {
  std::uniform_real_distribution<double> u(0, 1), val(-2, 2);
  const int count = p + 1 + static_cast<int>(rng() % 6);
  std::vector<double> x(count), f(count), w(count);
  const double origin = rng() % 2 ? -300.0 : 0.25;
  for (int i = 0; i < count; ++i) {
    const double gap = rng() % 5 == 0 ? 2e-9 * 600 : std::pow(10.0, -3 + 4 * u(rng));
    x[i] = i == 0 ? origin : x[i - 1] + gap;
    f[i] = val(rng);
    w[i] = std::pow(10.0, -3 + 6 * u(rng));
  }
  std::vector<double> k;
  if (rng() % 2) {
    k.assign(p + 1, 0.0);
    std::vector<double> inner(count - p - 1);
    for (double& v : inner) v = 0.05 + 0.9 * u(rng);
    std::sort(inner.begin(), inner.end());
    for (size_t i = 1; i < inner.size(); ++i) inner[i] = std::max(inner[i], inner[i - 1] + 1e-3);
    k.insert(k.end(), inner.begin(), inner.end());
    k.insert(k.end(), p + 1, std::max(1.0, inner.empty() ? 1.0 : inner.back() + 1e-3));
  }
  return test::curve({.degree = p, .abscissas = x, .values = f, .weights = w, .knots = k});
}

TEST(FactorCurve, ParameterSolveAgreesWithBisectionToAdjacentDoubles) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % 5;
    const FactorCurve c = randomPointsCurve(rng, p);
    const double s0 = c.rangeMin(), sn = c.rangeMax();
    for (int i = 0; i < 150; ++i) {
      double s = s0 + (sn - s0) * u(rng);
      if (i == 0) s = std::nextafter(s0, sn);
      if (i == 1) s = std::nextafter(sn, s0);
      if (i == 2) s = s0;
      if (i == 3) s = sn;
      if (i >= 4 && i < 4 + static_cast<int>(c.abscissas().size()))
        s = c.abscissas()[i - 4];  // at the control points' abscissas
      const double t = c.solveParameter(s);
      ASSERT_GE(t, c.knots().front());
      ASSERT_LE(t, c.knots().back());
      const auto [lo, hi] = bisectToAdjacentDoubles(c, s);
      const double res = std::fabs(c.atParameter(t).s - s);
      const double tol = 1e-13 * std::max(1.0, std::fabs(s));
      // Within the tolerance, or no worse than the reference bracket of adjacent doubles.
      const double ref_res =
          std::min(std::fabs(c.atParameter(lo).s - s), std::fabs(c.atParameter(hi).s - s));
      EXPECT_TRUE(res <= tol || res <= ref_res)
          << "trial " << trial << " p=" << p << " s=" << s << " res=" << res;
      // The factor agrees with the reference's, to the slope times the allowed error in s.
      const FactorCurve::ParamSample ref = c.atParameter(hi);
      const double slope = ref.ds > 0 ? std::fabs(ref.df / ref.ds) : 0.0;
      const CurveSample got = c.evaluate(s);
      EXPECT_NEAR(got.value, ref.f,
                  (slope + 1) * (tol + ref_res) * 4 + 1e-15 * (1 + std::fabs(ref.f)) +
                      std::fabs(c.atParameter(lo).f - ref.f))
          << "trial " << trial << " p=" << p << " s=" << s;
    }
  }
}

TEST(FactorCurve, EvaluateIsTheSampleAtTheSolvedParameterBitForBit) {
  // evaluate() reuses the solve's last sample: it must equal a fresh atParameter at that t, for
  // every s, in any order (key tables and single points read the curve the same way).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int p = 1; p <= 5; ++p) {
    const FactorCurve c = randomPointsCurve(rng, p);
    std::vector<double> s(500);
    for (double& v : s) v = c.rangeMin() + (c.rangeMax() - c.rangeMin()) * u(rng);
    std::vector<CurveSample> first;
    for (double v : s) {
      const CurveSample got = c.evaluate(v);
      const FactorCurve::ParamSample at = c.atParameter(c.solveParameter(v));
      EXPECT_EQ(got.value, at.f);
      EXPECT_EQ(got.slope, at.df / at.ds);
      first.push_back(got);
    }
    std::sort(s.begin(), s.end());  // another order, another history: the same bits
    std::vector<double> again(s.size());
    for (size_t i = 0; i < s.size(); ++i) again[i] = c.evaluate(s[i]).value;
    for (size_t i = 0; i < s.size(); ++i) EXPECT_EQ(again[i], c.evaluate(s[i]).value);
  }
}

// A curve with |c|'s abscissas, weights, knots and degree but other values: the same solve.
FactorCurve sibling(const FactorCurve& c, std::mt19937& rng) {
  std::uniform_real_distribution<double> val(-50, 50);
  std::vector<double> f(c.values().size());
  for (double& v : f) v = val(rng);
  return test::curve({.degree = c.degree(),
                      .abscissas = c.abscissas(),
                      .values = f,
                      .weights = c.weights(),
                      .knots = c.knots()});
}

// Adversarial geometries of degree |p| for the shared solve: weights over twelve decades,
// abscissas crowded to the minimum spacing (near-vertical s(t)), repeated interior knots,
// and high-weight clusters that make s(t) flat between them.
std::vector<FactorCurve> adversarialCurves(std::mt19937& rng, int p) {
  std::vector<FactorCurve> out;
  for (int i = 0; i < 4; ++i) out.push_back(randomPointsCurve(rng, p));
  const int count = p + 4;
  std::vector<double> x(count), f(count, 1.0), w(count);
  for (int i = 0; i < count; ++i) {
    // A crowded start, at the minimum spacing (1e-9 of the extent): nearly vertical there.
    x[i] = i == 0 ? 0.0 : i == 1 ? 1.01e-9 * (count + 1) : 1.0 + i;
    w[i] = std::pow(10.0, i % 2 ? 6.0 : -6.0);
  }
  out.push_back(test::curve({.degree = p, .abscissas = x, .values = f, .weights = w}));
  // Repeated interior knots (up to multiplicity p: a kink in s(t)), weights 1e-12 to 1e12.
  std::vector<double> k(p + 1, 0.0);
  const int repeats = std::min(p, count - p - 1);
  for (int m = 0; m < repeats; ++m) k.push_back(0.5);
  for (int m = repeats; m < count - p - 1; ++m) k.push_back(0.7 + 0.1 * (m - repeats));
  k.insert(k.end(), p + 1, 1.0);
  for (int i = 0; i < count; ++i) {
    x[i] = -0.5 + 0.25 * i;
    w[i] = i == 1 ? 1e-12 : i == count - 2 ? 1e12 : 1.0;
  }
  out.push_back(test::curve({.degree = p, .abscissas = x, .values = f, .weights = w, .knots = k}));
  return out;
}

// The coordinates to try on |c|: random ones, both range ends and just inside and outside,
// ±0, the abscissas, and the images s(knot) of the span ends.
std::vector<double> hardCoordinates(const FactorCurve& c, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double s0 = c.rangeMin(), sn = c.rangeMax();
  std::vector<double> s = {s0,
                           sn,
                           std::nextafter(s0, sn),
                           std::nextafter(sn, s0),
                           std::nextafter(s0, -1e300),
                           std::nextafter(sn, 1e300),
                           0.0,
                           -0.0,
                           s0 - 1,
                           sn + 1};
  for (double a : c.abscissas()) s.push_back(a);
  for (double k : c.knots()) {
    const double at = c.atParameter(k).s;
    s.push_back(at);
    s.push_back(std::nextafter(at, -1e300));
    s.push_back(std::nextafter(at, 1e300));
  }
  for (int i = 0; i < 301; ++i) s.push_back(s0 + (sn - s0) * u(rng));  // an odd count in all
  return s;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

TEST(FactorCurve, SharedSolveGivesEvaluateBitForBit) {
  // Key tables solve t(s) once for every curve with the same solve and take each curve's
  // value at that t, two parameters at a time: it must be evaluate(s), bit for bit, in any
  // order and at any position in the batch.
  std::mt19937 rng(17);
  for (int p = 1; p <= 5; ++p) {
    for (const FactorCurve& base : adversarialCurves(rng, p)) {
      const FactorCurve other = sibling(base, rng);
      ASSERT_TRUE(base.sharesParameter(other));
      ASSERT_TRUE(other.sharesParameter(base));
      std::vector<double> s = hardCoordinates(base, rng);
      for (int order = 0; order < 2; ++order) {
        if (order == 1) std::shuffle(s.begin(), s.end(), rng);
        std::vector<double> t(s.size());
        for (size_t i = 0; i < s.size(); ++i) {
          t[i] = base.solveParameter(s[i]);
          ASSERT_TRUE(sameBits(t[i], other.solveParameter(s[i]))) << "p=" << p << " s=" << s[i];
        }
        for (const FactorCurve* c : {&base, &other}) {
          for (size_t offset : {size_t{0}, size_t{1}}) {  // pairs split either way
            std::vector<double> got(s.size() - offset);
            c->valuesAtParameters(std::span(t).subspan(offset), got);
            for (size_t i = offset; i < s.size(); ++i) {
              const CurveSample want = c->evaluate(s[i]);
              ASSERT_TRUE(sameBits(got[i - offset], want.value))
                  << "p=" << p << " s=" << s[i] << ": " << got[i - offset] << " vs " << want.value;
              const CurveSample solved = c->evaluateSolved(s[i], t[i]);
              ASSERT_TRUE(sameBits(solved.value, want.value)) << "p=" << p << " s=" << s[i];
              ASSERT_TRUE(sameBits(solved.slope, want.slope)) << "p=" << p << " s=" << s[i];
            }
          }
        }
      }
    }
  }
}

TEST(FactorCurve, SharesParameterOnlyWithTheSameSolve) {
  const std::vector<double> x = {0, 0.3, 0.7, 1}, f = {0, 1, 2, 3}, w = {1, 2, 1, 1};
  const FactorCurve c = test::curve({.degree = 3, .abscissas = x, .values = f, .weights = w});
  EXPECT_TRUE(c.sharesParameter(
      test::curve({.degree = 3, .abscissas = x, .values = {5, 5, 5, 5}, .weights = w})));
  EXPECT_FALSE(c.sharesParameter(
      test::curve({.degree = 2, .abscissas = x, .values = f, .weights = w})));  // degree
  EXPECT_FALSE(c.sharesParameter(test::curve(
      {.degree = 3, .abscissas = x, .values = f, .weights = {1, 2, 1, 1.5}})));  // weights
  EXPECT_FALSE(c.sharesParameter(test::curve(
      {.degree = 3, .abscissas = {0, 0.3, 0.71, 1}, .values = f, .weights = w})));  // abscissas
  EXPECT_FALSE(c.sharesParameter(test::curve({.degree = 3,
                                              .abscissas = {-0.0, 0.3, 0.7, 1},
                                              .values = f,
                                              .weights = w})));  // -0 is not +0
  const FactorCurve five =
      test::curve({.degree = 3, .abscissas = {0, 0.2, 0.3, 0.7, 1}, .values = {0, 1, 2, 3, 4}});
  EXPECT_FALSE(five.sharesParameter(test::curve({.degree = 3,
                                                 .abscissas = {0, 0.2, 0.3, 0.7, 1},
                                                 .values = {0, 1, 2, 3, 4},
                                                 .knots = {0, 0, 0, 0, 0.6, 1, 1, 1, 1}})));
}

TEST(FactorCurve, HoldsItsEndValuesOutsideItsRange) {
  const FactorCurve v = test::curve({.degree = 3, .values = {2, 0, 5, 3}});
  EXPECT_EQ(v.evaluate(-0.5).value, v.evaluate(0).value);
  EXPECT_EQ(v.evaluate(7).value, v.evaluate(1).value);
  EXPECT_DOUBLE_EQ(v.evaluate(1.5).value, 3.0);
  EXPECT_EQ(v.evaluate(-0.5).slope, 0.0);
  EXPECT_EQ(v.evaluate(1.5).slope, 0.0);
  EXPECT_NE(v.evaluate(0).slope, 0.0) << "one-sided slope at the end itself";
  const FactorCurve q =
      test::curve({.degree = 2, .abscissas = {-0.3, 0, 0.3}, .values = {0.5, 1, -2}});
  EXPECT_DOUBLE_EQ(q.evaluate(-10).value, 0.5);
  EXPECT_DOUBLE_EQ(q.evaluate(10).value, -2);
  EXPECT_EQ(q.evaluate(-10).slope, 0.0);
  EXPECT_EQ(q.evaluate(10).slope, 0.0);
}

TEST(FactorCurve, NonIncreasingAbscissasAreRejectedNamingThePoint) {
  CurveSpec s;
  s.degree = 2;
  s.abscissas = {0, 0.5, 0.5, 1};
  s.values = {0, 1, 2, 3};
  Error e = buildError(s);
  EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  EXPECT_EQ(e.where(), "t.json: /channels/0/keys/1/curve/points/2");
  EXPECT_NE(std::string(e.what()).find("increase strictly"), std::string::npos);
  s.abscissas = {0, 0.5, 0.7, 0.6, 1};
  s.values = {0, 1, 2, 3, 4};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/points/3");
}

TEST(FactorCurve, InvalidSpecsAreRejectedNamingThePlace) {
  CurveSpec s;
  s.degree = 3;
  s.values = {0, 1, 2};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/values") << "too few";
  s.degree = 6;
  s.values = {0, 1, 2, 3, 4, 5, 6};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/degree");
  s.degree = 2;
  s.values = {0, 1, NAN};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/values/2");
  s.values = {0, 1, 2};
  s.weights = {1, 0, 1};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/weights/1");
  s.weights = {1, -1, 1};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/weights/1");
  s.weights = {1, 1};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/weights");
  s.weights = {};
  s.knots = {0, 0, 0, 2, 2, 2};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/knots")
      << "a values curve's knots run from 0 to 1";
  s.knots = {0, 0, 0, 1, 1, 1, 1};
  EXPECT_EQ(buildError(s).where(), "t.json: /channels/0/keys/1/curve/knots") << "wrong count";
}

}  // namespace
}  // namespace fcd
