// B-spline basis (Piegl & Tiller A2.1-A2.3) against the Cox-de Boor recursion written out in
// tests/support/reference.h.
#include "nurbs/basis.h"

#include <gtest/gtest.h>

#include <vector>

#include "support/reference.h"

namespace fcd {
namespace {

using test::coxDeBoor;
using test::coxDeBoorSlope;

struct KnotCase {
  int p;
  std::vector<double> knots;  // full clamped form
};

std::vector<KnotCase> cases() {
  return {
      {1, {0, 0, 1, 1}},
      {1, {0, 0, 0.25, 0.5, 1, 1}},
      {2, {0, 0, 0, 0.3, 0.3, 0.8, 1, 1, 1}},  // interior knot of multiplicity 2 = p
      {3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}},
      {3, {0, 0, 0, 0, 0.1, 0.2, 0.7, 1, 1, 1, 1}},
      {4, {-2, -2, -2, -2, -2, 0.5, 3, 3, 3, 3, 3}},  // not over [0, 1]
      {5, {0, 0, 0, 0, 0, 0, 0.4, 0.6, 1, 1, 1, 1, 1, 1}},
  };
}

std::vector<double> samples(const std::vector<double>& knots) {
  std::vector<double> t;
  const double lo = knots.front(), hi = knots.back();
  for (int i = 0; i <= 40; ++i) t.push_back(lo + (hi - lo) * i / 40.0);
  for (double k : knots) t.push_back(k);  // every knot, where spans change
  return t;
}

TEST(Basis, MatchesCoxDeBoorRecursion) {
  for (const KnotCase& c : cases()) {
    const int p = c.p, n = static_cast<int>(c.knots.size()) - p - 2;
    for (double t : samples(c.knots)) {
      const int span = findSpan(n, p, t, c.knots);
      ASSERT_GE(span, p);
      ASSERT_LE(span, n);
      EXPECT_LT(c.knots[span], c.knots[span + 1]) << "span must be non-empty";
      std::vector<double> v(p + 1), d(p + 1);
      basisFunctions(span, t, p, c.knots, v, d);
      for (int i = 0; i <= n; ++i) {
        const int j = i - (span - p);
        const double got = (j >= 0 && j <= p) ? v[j] : 0.0;
        EXPECT_NEAR(got, coxDeBoor(i, p, t, c.knots), 1e-14)
            << "p=" << p << " i=" << i << " t=" << t;
      }
    }
  }
}

TEST(Basis, PartitionOfUnityAndNonNegative) {
  for (const KnotCase& c : cases()) {
    const int p = c.p, n = static_cast<int>(c.knots.size()) - p - 2;
    for (double t : samples(c.knots)) {
      std::vector<double> v(p + 1), d(p + 1);
      basisFunctions(findSpan(n, p, t, c.knots), t, p, c.knots, v, d);
      double sum = 0, dsum = 0;
      for (int j = 0; j <= p; ++j) {
        EXPECT_GE(v[j], -1e-15);
        sum += v[j];
        dsum += d[j];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "p=" << p << " t=" << t;
      EXPECT_NEAR(dsum, 0.0, 1e-11) << "the slopes of a partition of unity sum to 0";
    }
  }
}

TEST(Basis, SlopesMatchDerivativeFormulaAndFiniteDifferences) {
  for (const KnotCase& c : cases()) {
    const int p = c.p, n = static_cast<int>(c.knots.size()) - p - 2;
    const double lo = c.knots.front(), hi = c.knots.back(), h = 1e-6 * (hi - lo);
    for (int k = 1; k < 40; ++k) {
      const double t = lo + (hi - lo) * (k + 0.37) / 40.0;
      // Stay away from knots, where the derivative of a low-degree basis jumps.
      bool near_knot = false;
      for (double u : c.knots) near_knot = near_knot || std::fabs(t - u) < 4 * h;
      if (near_knot || t >= hi) continue;
      const int span = findSpan(n, p, t, c.knots);
      std::vector<double> v(p + 1), d(p + 1);
      basisFunctions(span, t, p, c.knots, v, d);
      for (int j = 0; j <= p; ++j) {
        const int i = span - p + j;
        EXPECT_NEAR(d[j], coxDeBoorSlope(i, p, t, c.knots), 1e-9 * (1 + std::fabs(d[j])));
        const double fd =
            (coxDeBoor(i, p, t + h, c.knots) - coxDeBoor(i, p, t - h, c.knots)) / (2 * h);
        EXPECT_NEAR(d[j], fd, 1e-5 * (1 + std::fabs(d[j]))) << "p=" << p << " t=" << t;
      }
    }
  }
}

TEST(Basis, SpanAtTheEndsIsTheFirstAndLastNonEmptySpan) {
  const std::vector<double> k{0, 0, 0, 0.5, 1, 1, 1};  // p = 2, n = 3
  EXPECT_EQ(findSpan(3, 2, 0.0, k), 2);
  EXPECT_EQ(findSpan(3, 2, -1.0, k), 2) << "clamped to the domain";
  EXPECT_EQ(findSpan(3, 2, 0.5, k), 3);
  EXPECT_EQ(findSpan(3, 2, 1.0, k), 3);
  EXPECT_EQ(findSpan(3, 2, 7.0, k), 3);
  std::vector<double> v(3);
  basisFunctions(3, 1.0, 2, k, v, {});
  EXPECT_DOUBLE_EQ(v[2], 1.0) << "the last basis function is 1 at the right end";
  basisFunctions(2, 0.0, 2, k, v, {});
  EXPECT_DOUBLE_EQ(v[0], 1.0) << "the first basis function is 1 at the left end";
}

}  // namespace
}  // namespace fcd
