// Key blending (the method's blend of key curves), step and hold, the key-blend identity, and
// Watt's space-time form θ = θ0 f(w) f(t) against the same animation written as keyed curves.
#include "anim/key_blend.h"

#include <gtest/gtest.h>

#include "support/curves.h"
#include "support/reference.h"

namespace fcd {
namespace {

Channel channel(std::vector<Key> keys) {
  Channel c;
  c.target = *parseTarget("Sx(w)");
  c.keys = std::move(keys);
  return c;
}

const FrameRange kRange{1, 48, 1};

TEST(KeyBlend, LinearWeightsBetweenKeysAndHoldOutside) {
  const Channel c = channel({{1, test::curve({.degree = 3, .values = {1, 1, 1, 1}})},
                             {10, test::curve({.degree = 3, .values = {1, 2, 3, 4}})},
                             {20, test::curve({.degree = 3, .values = {0, 0, 0, 1}})}});
  KeyBlend b = keyBlendAt(c, 4, kRange);
  EXPECT_EQ(b.key[0], 0);
  EXPECT_EQ(b.key[1], 1);
  EXPECT_DOUBLE_EQ(b.weight[0], (10.0 - 4) / 9);
  EXPECT_DOUBLE_EQ(b.weight[1], (4.0 - 1) / 9);
  b = keyBlendAt(c, 17.5, kRange);
  EXPECT_EQ(b.key[0], 1);
  EXPECT_EQ(b.key[1], 2);
  EXPECT_DOUBLE_EQ(b.weight[0], 0.25);
  EXPECT_DOUBLE_EQ(b.weight[1], 0.75);
  for (double f : {-100.0, 0.0, 1.0}) {
    b = keyBlendAt(c, f, kRange);
    EXPECT_EQ(b.key[0], 0) << f;
    EXPECT_EQ(b.weight[0], 1.0);
    EXPECT_EQ(b.weight[1], 0.0);
  }
  for (double f : {20.0, 21.0, 1e6}) {
    b = keyBlendAt(c, f, kRange);
    EXPECT_EQ(b.key[0], 2) << f;
    EXPECT_EQ(b.weight[0], 1.0);
    EXPECT_EQ(b.weight[1], 0.0);
  }
  b = keyBlendAt(c, 10, kRange);  // exactly on a key: that key alone
  EXPECT_DOUBLE_EQ(b.weight[0] * (b.key[0] == 1) + b.weight[1] * (b.key[1] == 1), 1.0);
}

TEST(KeyBlend, SampleIsTheMethodsBlendOfKeyCurves) {
  // Different abscissas and weights: the blend is of curve values, whatever the control points.
  const FactorCurve f1 = test::curve({.degree = 3,
                                      .abscissas = {0, 0.3, 0.6, 1},
                                      .values = {0, 1, 0.5, 2},
                                      .weights = {1, 2, 1, 1}});
  const FactorCurve f2 = test::curve(
      {.degree = 2, .abscissas = {-0.2, 0.5, 1.2}, .values = {1, -1, 2}, .weights = {1, 5, 1}});
  const Channel c = channel({{5, f1}, {25, f2}});
  for (double t : {5.0, 7.0, 12.5, 24.0, 25.0})
    for (int i = 0; i <= 20; ++i) {
      const double s = i / 20.0;
      const double expected =
          ((25 - t) * f1.evaluate(s).value + (t - 5) * f2.evaluate(s).value) / 20;
      const double slope = ((25 - t) * f1.evaluate(s).slope + (t - 5) * f2.evaluate(s).slope) / 20;
      const CurveSample got = sampleChannel(c, keyBlendAt(c, t, kRange), s);
      EXPECT_NEAR(got.value, expected, 1e-14) << "t=" << t << " s=" << s;
      EXPECT_NEAR(got.slope, slope, 1e-12) << "t=" << t << " s=" << s;
    }
}

TEST(KeyBlend, StepHoldsTheEarlierKey) {
  Channel c = channel({{1, test::curve({.degree = 1, .values = {1, 1}})},
                       {10, test::curve({.degree = 1, .values = {2, 2}})},
                       {20, test::curve({.degree = 1, .values = {3, 3}})}});
  c.interpolation = Interpolation::Step;
  const std::pair<double, double> expect[] = {{0, 1},  {1, 1},    {9.99, 1}, {10, 2},
                                              {15, 2}, {19.5, 2}, {20, 3},   {99, 3}};
  for (const auto& [frame, value] : expect)
    EXPECT_DOUBLE_EQ(sampleChannel(c, keyBlendAt(c, frame, kRange), 0.5).value, value) << frame;
}

// Values and points forms: when both keys share degree, knots, weights (and abscissas), blending
// the curves equals the curve of the blended control points.
TEST(KeyBlend, BlendOfCurvesEqualsCurveOfBlendedControlPoints) {
  const std::vector<double> a{1.0, 0.9, 0.7, 0.5, 0.4}, b{0.2, 1.5, -0.3, 1.1, 2.0};
  const std::vector<double> w{1.0, 2.0, 0.5, 2.0, 1.0}, k{0, 0, 0, 0, 0.3, 1, 1, 1, 1};
  const std::vector<double> x{-0.1, 0.2, 0.5, 0.55, 1.3};
  for (bool points : {false, true}) {
    const std::vector<double> xs = points ? x : std::vector<double>{};
    const Channel c = channel(
        {{1, test::curve({.degree = 3, .abscissas = xs, .values = a, .weights = w, .knots = k})},
         {48, test::curve({.degree = 3, .abscissas = xs, .values = b, .weights = w, .knots = k})}});
    for (double t : {1.0, 2.0, 17.0, 30.5, 47.0, 48.0}) {
      const double alpha = (t - 1) / 47;
      std::vector<double> blended(a.size());
      for (size_t i = 0; i < a.size(); ++i) blended[i] = (1 - alpha) * a[i] + alpha * b[i];
      const FactorCurve direct =
          test::curve({.degree = 3, .abscissas = xs, .values = blended, .weights = w, .knots = k});
      const KeyBlend kb = keyBlendAt(c, t, kRange);
      for (int i = -4; i <= 44; ++i) {
        const double s = i / 40.0;
        EXPECT_NEAR(sampleChannel(c, kb, s).value, direct.evaluate(s).value, 1e-13)
            << (points ? "points" : "values") << " t=" << t << " s=" << s;
        EXPECT_NEAR(sampleChannel(c, kb, s).slope, direct.evaluate(s).slope, 1e-11);
      }
    }
  }
}

TEST(KeyBlend, ValuesTimeCurveSpansTheFrameRange) {
  Channel c = channel({{1, test::curve({.degree = 1, .values = {1, 1}})}});
  c.time_curve = test::curve({.degree = 1, .values = {0, 1}});
  c.amplitude = 3;
  EXPECT_DOUBLE_EQ(timeFactor(c, 1, kRange), 0.0);
  EXPECT_DOUBLE_EQ(timeFactor(c, 48, kRange), 1.0);
  EXPECT_DOUBLE_EQ(timeFactor(c, 24.5, kRange), 0.5);
  EXPECT_DOUBLE_EQ(timeFactor(c, 100, kRange), 1.0) << "holds after the range";
  EXPECT_DOUBLE_EQ(sampleChannel(c, keyBlendAt(c, 24.5, kRange), 0.3).value, 1.5);
  c.time_curve.reset();
  EXPECT_EQ(timeFactor(c, 24.5, kRange), 1.0);
  EXPECT_DOUBLE_EQ(sampleChannel(c, keyBlendAt(c, 24.5, kRange), 0.3).value, 3.0);
}

// Watt: θ(w, t) = θ0 f(w) f(t). The same motion as keyed curves k·θ0·f(w), with k = f(t_k)
// at each key frame t_k, agrees with it at the keys.
TEST(KeyBlend, WattSpaceTimeFormEqualsKeyedCurvesAtTheKeys) {
  const double theta0 = 30;
  const std::vector<double> fw{0.0, 0.1, 0.4, 1.0};  // f(w), cubic Bezier; f(0) = 0
  const std::vector<double> tx{1, 12, 24, 36, 48}, ty{0, 1, 0, 1, 0}, tw(5, 1.0);
  Channel watt = channel({{1, test::curve({.degree = 3, .values = fw})}});
  watt.target = *parseTarget("Ry(w)");
  watt.amplitude = theta0;
  watt.time_curve = test::curve({.degree = 2, .abscissas = tx, .values = ty});
  const auto tk = test::refUniformKnots(5, 2);

  const std::vector<double> key_frames{1, 5, 12, 18.5, 24, 30, 36, 47, 48};
  std::vector<Key> keys;
  for (double t : key_frames) {
    const double k = test::refPointsCurve(tx, ty, tw, 2, tk, t);  // f(t), independently
    std::vector<double> scaled;
    for (double v : fw) scaled.push_back(k * theta0 * v);
    keys.push_back({t, test::curve({.degree = 3, .values = scaled})});
  }
  Channel keyed = channel(std::move(keys));
  keyed.target = watt.target;

  for (double t : key_frames)
    for (int i = 0; i <= 20; ++i) {
      const double w = i / 20.0;
      const double a = sampleChannel(watt, keyBlendAt(watt, t, kRange), w).value;
      const double b = sampleChannel(keyed, keyBlendAt(keyed, t, kRange), w).value;
      const double closed =
          theta0 * test::bernstein(fw, w) * test::refPointsCurve(tx, ty, tw, 2, tk, t);
      EXPECT_NEAR(a, b, 1e-11) << "t=" << t << " w=" << w;
      EXPECT_NEAR(a, closed, 1e-11) << "t=" << t << " w=" << w;
    }
  // Between keys Watt's form is still θ0 f(w) f(t).
  for (double t : {2.0, 13.3, 40.0})
    EXPECT_NEAR(sampleChannel(watt, keyBlendAt(watt, t, kRange), 0.75).value,
                theta0 * test::bernstein(fw, 0.75) * test::refPointsCurve(tx, ty, tw, 2, tk, t),
                1e-11);
}

}  // namespace
}  // namespace fcd
