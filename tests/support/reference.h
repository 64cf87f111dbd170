// Independent reference computations for tests: textbook formulas written out directly, sharing
// no code with src/, so that a test compares the library against the definition, not itself.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "core/vec.h"

namespace fcd::test {

// Cox-de Boor recursion for N_{i,p}(t), with 0/0 = 0. The last non-empty span is closed on the
// right so that a clamped curve reaches its last control point at t = knots.back().
inline double coxDeBoor(int i, int p, double t, const std::vector<double>& knots) {
  if (p == 0) {
    const double a = knots[i], b = knots[i + 1];
    if (a < b && t >= a && t < b) return 1.0;
    if (a < b && t == knots.back() && b == knots.back()) return 1.0;
    return 0.0;
  }
  double r = 0.0;
  const double d1 = knots[i + p] - knots[i], d2 = knots[i + p + 1] - knots[i + 1];
  if (d1 > 0) r += (t - knots[i]) / d1 * coxDeBoor(i, p - 1, t, knots);
  if (d2 > 0) r += (knots[i + p + 1] - t) / d2 * coxDeBoor(i + 1, p - 1, t, knots);
  return r;
}

// dN_{i,p}/dt = p N_{i,p-1}/(u_{i+p} - u_i) - p N_{i+1,p-1}/(u_{i+p+1} - u_{i+1}).
inline double coxDeBoorSlope(int i, int p, double t, const std::vector<double>& knots) {
  if (p == 0) return 0.0;
  double r = 0.0;
  const double d1 = knots[i + p] - knots[i], d2 = knots[i + p + 1] - knots[i + 1];
  if (d1 > 0) r += p / d1 * coxDeBoor(i, p - 1, t, knots);
  if (d2 > 0) r -= p / d2 * coxDeBoor(i + 1, p - 1, t, knots);
  return r;
}

// p+1 copies of 0, evenly spaced interior knots, p+1 copies of 1.
inline std::vector<double> refUniformKnots(int count, int p) {
  std::vector<double> k(p + 1, 0.0);
  const int interior = count - 1 - p;
  for (int i = 1; i <= interior; ++i) k.push_back(static_cast<double>(i) / (interior + 1));
  k.insert(k.end(), p + 1, 1.0);
  return k;
}

// The rational combination Σ w_i c_i N_i(t) / Σ w_i N_i(t).
inline double refRational(const std::vector<double>& c, const std::vector<double>& w, int p,
                          const std::vector<double>& knots, double t) {
  double num = 0, den = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    const double n = coxDeBoor(static_cast<int>(i), p, t, knots);
    num += w[i] * c[i] * n;
    den += w[i] * n;
  }
  return num / den;
}

// A points-form factor curve evaluated by plain bisection on its abscissa s(t), which is
// increasing for increasing abscissas and positive weights. Holds the end values outside.
inline double refPointsCurve(const std::vector<double>& s, const std::vector<double>& f,
                             const std::vector<double>& w, int p, const std::vector<double>& knots,
                             double x) {
  if (x <= s.front()) return f.front();
  if (x >= s.back()) return f.back();
  double lo = knots.front(), hi = knots.back();
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (refRational(s, w, p, knots, mid) < x ? lo : hi) = mid;
  }
  return refRational(f, w, p, knots, 0.5 * (lo + hi));
}

// Bernstein polynomial form of a Bezier function (a clamped curve with p+1 control values).
inline double bernstein(const std::vector<double>& c, double t) {
  const int p = static_cast<int>(c.size()) - 1;
  double r = 0, binom = 1;
  for (int i = 0; i <= p; ++i) {
    r += binom * std::pow(t, i) * std::pow(1 - t, p - i) * c[i];
    binom = binom * (p - i) / (i + 1);
  }
  return r;
}

// Elementary rotations written out as matrices (right-handed, counter-clockwise).
inline Mat3 refRotX(double a) {
  Mat3 m;
  m.m = {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}};
  return m;
}
inline Mat3 refRotY(double a) {
  Mat3 m;
  m.m = {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}};
  return m;
}
inline Mat3 refRotZ(double a) {
  Mat3 m;
  m.m = {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}};
  return m;
}

inline double degrees(double d) {
  return d * std::numbers::pi / 180.0;
}

// Column |axis| of f's Jacobian at |p| by central differences: (f(p + h e) - f(p - h e)) / 2h,
// the check of every analytic Jacobian (error O(h^2) for a smooth f).
template <typename F>
Vec3 centralDifference(const F& f, Vec3 p, int axis, double h) {
  Vec3 plus = p, minus = p;
  plus[axis] += h;
  minus[axis] -= h;
  return (1 / (2 * h)) * (f(plus) - f(minus));
}

}  // namespace fcd::test
