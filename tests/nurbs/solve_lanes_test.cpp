// The lane solve (solve_lanes.h) through FactorCurve::solveParameters and valuesAt: bit for bit
// the scalar solveParameter and evaluate, on adversarial curves, at every lane position and
// tail length, on every lane path the machine has.
#include "nurbs/solve_lanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "nurbs/factor_curve.h"
#include "support/curves.h"

namespace fcd {
namespace {

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

std::vector<int> lanePaths() {
  std::vector<int> paths{1};
  for (int lanes : {2, 4})
    if (solveLanes(lanes)) paths.push_back(lanes);
  return paths;
}

// Increasing abscissas over [lo, hi] with random gaps, random values.
CurveSpec randomSpec(std::mt19937& rng, int degree, int count, double lo, double hi) {
  std::uniform_real_distribution<double> u(0.05, 1.0), v(-3.0, 3.0);
  CurveSpec spec;
  spec.degree = degree;
  std::vector<double> gaps(static_cast<std::size_t>(count - 1));
  double total = 0;
  for (double& g : gaps) total += (g = u(rng));
  double x = lo;
  spec.abscissas.push_back(lo);
  for (int i = 0; i + 1 < count; ++i) {
    x += (hi - lo) * gaps[static_cast<std::size_t>(i)] / total;
    spec.abscissas.push_back(i + 2 == count ? hi : x);
  }
  for (int i = 0; i < count; ++i) spec.values.push_back(v(rng));
  return spec;
}

std::vector<CurveSpec> adversarialCurves() {
  std::mt19937 rng(17);
  std::vector<CurveSpec> specs;
  for (int p = 1; p <= 5; ++p) {
    specs.push_back(randomSpec(rng, p, p + 1, 0.0, 1.0));  // one span
    specs.push_back(randomSpec(rng, p, p + 4, -0.05, 1.07));
    // Weights over decades.
    CurveSpec w = randomSpec(rng, p, p + 5, -1.0, 1.0);
    std::uniform_real_distribution<double> e(-8.0, 8.0);
    for (std::size_t i = 0; i < w.values.size(); ++i) w.weights.push_back(std::pow(10.0, e(rng)));
    specs.push_back(w);
    // Extreme weights at the limits, alternating.
    CurveSpec x = randomSpec(rng, p, p + 3, -2.0, 3.0);
    for (std::size_t i = 0; i < x.values.size(); ++i) x.weights.push_back(i % 2 ? 1e12 : 1e-12);
    specs.push_back(x);
    // Large and tiny ranges.
    specs.push_back(randomSpec(rng, p, p + 3, -1e6, 1e6));
    specs.push_back(randomSpec(rng, p, p + 3, 1e-3, 1e-3 + 1e-6));
  }
  // Repeated knots (multiplicity 2 and 3 inside), degree 3, with uneven weights.
  {
    CurveSpec r = randomSpec(rng, 3, 7, 0.0, 1.0);
    r.knots = {0, 0, 0, 0, 0.3, 0.3, 0.3, 1, 1, 1, 1};
    r.weights = {1, 30, 0.01, 1, 100, 1, 1};
    specs.push_back(r);
    CurveSpec q = randomSpec(rng, 3, 8, -1.0, 1.0);
    q.knots = {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1};
    specs.push_back(q);
  }
  // Flat regions: abscissas at the minimum spacing, a span where s(t) hardly moves, around 0
  // (for ±0).
  {
    CurveSpec f;
    f.degree = 3;
    f.abscissas = {-1.0, -2e-9, 0.0, 2e-9, 4e-9, 1.0};
    f.values = {0.5, -1.0, 2.0, 0.25, 1.0, 3.0};
    specs.push_back(f);
    CurveSpec g = f;
    g.weights = {1e-6, 1e6, 1, 1e6, 1e-6, 1};
    specs.push_back(g);
    CurveSpec h;
    h.degree = 2;
    h.abscissas = {0.0, 0.5, 0.5 + 2e-9, 0.5 + 4e-9, 1.0};
    h.values = {1, 2, 3, 4, 5};
    specs.push_back(h);
  }
  return specs;
}

// The coordinates to solve for: random ones over and around the range, the curve's s at its
// knots and at the solve table's sample parameters (64 per span) and their neighbours, the
// range's ends and their neighbours, ±0.
std::vector<double> probes(const FactorCurve& c, std::mt19937& rng) {
  std::vector<double> s;
  const double s0 = c.rangeMin(), sn = c.rangeMax(), pad = 0.1 * (sn - s0);
  std::uniform_real_distribution<double> u(s0 - pad, sn + pad), in(s0, sn);
  for (int i = 0; i < 300; ++i) s.push_back(i % 3 ? in(rng) : u(rng));
  const std::vector<double>& k = c.knots();
  const int p = c.degree();
  for (std::size_t span = static_cast<std::size_t>(p); span + 1 < k.size() - p + 1; ++span) {
    const double a = k[span], b = k[span + 1];
    if (!(b > a)) continue;
    for (int m = 0; m <= FactorCurve::kSolveSamples; m += (m < 4 || m > 60) ? 1 : 7) {
      const double x = c.atParameter(a + (b - a) * (static_cast<double>(m) / 64)).s;
      const double inf = std::numeric_limits<double>::infinity();
      for (double y : {x, std::nextafter(x, -inf), std::nextafter(x, inf)}) s.push_back(y);
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double y :
       {s0, sn, std::nextafter(s0, inf), std::nextafter(s0, -inf), std::nextafter(sn, inf),
        std::nextafter(sn, -inf), 0.0, -0.0, s0 - 1e9, sn + 1e9, 0.5 * (s0 + sn)})
    s.push_back(y);
  return s;
}

// Calls |check|(first, stride, off, len) on each run the lane paths are tried on: |s| strided by
// 1 and 3, the whole list and every start 0-3 with every length 0-9 (each lane position, each
// tail length); stops at the first fatal failure.
template <class Check>
void forEachRun(const std::vector<double>& s, const Check& check) {
  for (std::size_t stride : {std::size_t{1}, std::size_t{3}}) {
    std::vector<double> strided(s.size() * stride, std::nan(""));
    for (std::size_t i = 0; i < s.size(); ++i) strided[i * stride] = s[i];
    std::vector<std::pair<std::size_t, std::size_t>> runs{{0, s.size()}};
    for (std::size_t off = 0; off < 4; ++off)
      for (std::size_t len = 0; len <= 9; ++len) runs.push_back({off, len});
    for (auto [off, len] : runs) {
      check(strided.data() + off * stride, stride, off, len);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(SolveLanes, ThePathsTheMachineHasAreBuiltIn) {
#if defined(__x86_64__)
  EXPECT_NE(solveLanes(2), nullptr);
  EXPECT_EQ(solveLanes(4) != nullptr, __builtin_cpu_supports("avx2") != 0);
#endif
  EXPECT_EQ(solveLanes(1), nullptr);
  EXPECT_EQ(solveLanes(3), nullptr);
}

TEST(SolveLanes, EqualTheScalarSolveBitForBit) {
  std::mt19937 rng(5);
  int curve_index = 0;
  for (const CurveSpec& spec : adversarialCurves()) {
    const FactorCurve c = test::curve(spec);
    const std::vector<double> s = probes(c, rng);
    std::vector<double> t_ref, f_ref;
    for (double x : s) {
      t_ref.push_back(c.solveParameter(x));
      f_ref.push_back(c.evaluate(x).value);
    }
    for (int lanes : lanePaths()) {
      forEachRun(s, [&](const double* first, std::size_t stride, std::size_t off, std::size_t len) {
        std::vector<double> t(len, -7.0), f(len, -7.0);
        c.solveParameters(first, stride, t, lanes);
        c.valuesAt(first, stride, f, lanes);
        for (std::size_t i = 0; i < len; ++i) {
          ASSERT_TRUE(sameBits(t[i], t_ref[off + i]))
              << "curve " << curve_index << " lanes " << lanes << " s=" << s[off + i]
              << " t=" << t[i] << " scalar " << t_ref[off + i];
          ASSERT_TRUE(sameBits(f[i], f_ref[off + i]))
              << "curve " << curve_index << " lanes " << lanes << " s=" << s[off + i]
              << " f=" << f[i] << " scalar " << f_ref[off + i];
        }
      });
    }
    ++curve_index;
  }
}

// A "values" curve's table is atParameter(clamp(s)).f without the derivatives: the same doubles
// as evaluate(s).value for every degree, rational weights, repeated knots, s at and next to the
// knots, ±0 and outside [0, 1], at every start and length.
TEST(SolveLanes, ValuesFormIsEvaluate) {
  const std::vector<FactorCurve> curves = {
      test::curve({.degree = 1, .values = {0, 180}}),
      test::curve({.degree = 2, .values = {1, -2, 0.5, 3}}),
      test::curve({.degree = 3, .values = {1, 1e-9, -3, 7, 2}, .weights = {1, 1e6, 0.5, 1e-6, 3}}),
      test::curve({.degree = 4,
                   .values = {0.1, 5, -5, 2, 0, 1},
                   .weights = {2, 1, 3, 1e-3, 1, 7},
                   .knots = {0, 0, 0, 0, 0, 0.3, 1, 1, 1, 1, 1}}),
      test::curve({.degree = 5,
                   .values = {1, 2, 3, -1, 0.25, 9, 4, -2},
                   .knots = {0, 0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1,
                             1}}),  // short form, a repeated inner knot
      test::curve({.degree = 2,
                   .values = {1, 2, 3, 4},
                   .knots = {0, 0, 0, 2e-9, 1, 1, 1}}),  // a span barely wide enough
  };
  std::vector<double> s{-0.5, -0.0, 0.0, 1e-300, 1e-12, 0.1, 0.3, 0.5, 0.99, 1.0, 1.5, 1e300};
  for (double k : {2e-9, 0.3, 0.5})
    s.insert(s.end(), {k, std::nextafter(k, 0.0), std::nextafter(k, 1.0)});
  for (int i = 0; i < 200; ++i) s.push_back(i / 199.0);
  for (std::size_t ci = 0; ci < curves.size(); ++ci) {
    const FactorCurve& c = curves[ci];
    for (int lanes : lanePaths()) {
      forEachRun(s, [&](const double* first, std::size_t stride, std::size_t off, std::size_t len) {
        std::vector<double> f(len, -7.0);
        c.valuesAt(first, stride, f, lanes);
        for (std::size_t i = 0; i < len; ++i)
          ASSERT_TRUE(sameBits(f[i], c.evaluate(s[off + i]).value))
              << "curve " << ci << " lanes " << lanes << " s=" << s[off + i] << " f=" << f[i]
              << " evaluate " << c.evaluate(s[off + i]).value;
      });
    }
  }
}

}  // namespace
}  // namespace fcd
