#include "core/trig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

namespace fcd {
namespace {

// Distance from the exact value (long double sinl/cosl, 11 more bits) in units of the last
// place of the double result.
double ulps(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(e), INFINITY) - std::fabs(e);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

void expectClose(double x, double& worst, double bound) {
  const SinCos sc = sinCos(x);
  const double es = ulps(sc.sin, sinl(x)), ec = ulps(sc.cos, cosl(x));
  worst = std::max({worst, es, ec});
  ASSERT_LE(es, bound) << "sin(" << x << ")";
  ASSERT_LE(ec, bound) << "cos(" << x << ")";
}

// Within four turns either way (what deformations use): about one ulp.
TEST(Trig, WithinAnUlpAndAHalfOfTheExactValues) {
  std::mt19937_64 rng(7);
  double worst = 0;
  std::uniform_real_distribution<double> turn(-8 * M_PI, 8 * M_PI);
  for (int i = 0; i < 300000; ++i) expectClose(turn(rng), worst, 1.5);
  // Around every quarter turn up to four turns, where the reduction cancels.
  for (int k = -16; k <= 16; ++k)
    for (double d : {-1e-9, -1e-6, 1e-12, 1e-6, 0.25, 0.785})
      expectClose(k * (M_PI / 2) + d, worst, 1.5);
  // Small angles, where sin x ≈ x.
  for (double x = 1e-300; x < 1; x *= 3.7)
    expectClose(x, worst, 1.5), expectClose(-x, worst, 1.5);
  std::printf("worst within four turns: %.3f ulp\n", worst);
}

// Far out, the reduction's own rounding adds up to an ulp.
TEST(Trig, WithinTwoAndAHalfUlpsFarOut) {
  std::mt19937_64 rng(8);
  double worst = 0;
  std::uniform_real_distribution<double> wide(-8e5, 8e5);
  for (int i = 0; i < 100000; ++i) expectClose(wide(rng), worst, 2.5);
  for (int k = -1000; k <= 1000; ++k)
    for (double d : {-1e-9, 1e-6, 0.785}) expectClose(k * 251.327412287 + d, worst, 2.5);
  std::printf("worst up to 8e5 radians: %.3f ulp\n", worst);
}

TEST(Trig, ExactWhereTheRotationsNeedIt) {
  EXPECT_EQ(sinCos(0.0).cos, 1.0);
  EXPECT_FALSE(std::signbit(sinCos(0.0).sin)) << "an axis without a curve turns by +0";
  EXPECT_TRUE(std::signbit(sinCos(-0.0).sin));
  for (double x : {0.1, 1.0, 2.5, 100.0, 12345.678}) {
    const SinCos a = sinCos(x), b = sinCos(-x);
    EXPECT_EQ(b.sin, -a.sin) << x;  // odd
    EXPECT_EQ(b.cos, a.cos) << x;   // even
  }
  EXPECT_TRUE(std::isnan(sinCos(NAN).sin));
  EXPECT_TRUE(std::isnan(sinCos(INFINITY).cos));
  // Past the reduction's range the C library answers.
  EXPECT_EQ(sinCos(1e7).sin, std::sin(1e7));
}

}  // namespace
}  // namespace fcd
