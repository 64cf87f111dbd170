#include "nurbs/knots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace fcd {

std::vector<double> uniformClampedKnots(int count, int p, double lo, double hi) {
  const int n = count - 1;
  std::vector<double> knots;
  knots.reserve(n + p + 2);
  for (int i = 0; i <= p; ++i) knots.push_back(lo);
  const int interior = n - p;  // knots strictly inside (lo, hi)
  for (int i = 1; i <= interior; ++i)
    knots.push_back(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(interior + 1));
  for (int i = 0; i <= p; ++i) knots.push_back(hi);
  return knots;
}

static std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

static void failKnots(const std::string& where, const std::string& message) {
  fail(ErrorKind::DataInvalid, where, message);
}

std::vector<double> clampedKnots(const std::vector<double>& given, int count, int p,
                                 const std::string& where) {
  const size_t full = static_cast<size_t>(count + p + 1);
  const size_t shortForm = static_cast<size_t>(count + p - 1);
  std::vector<double> knots;
  if (given.size() == full) {
    knots = given;
  } else if (given.size() == shortForm && p >= 1) {
    knots.reserve(full);
    knots.push_back(given.front());
    knots.insert(knots.end(), given.begin(), given.end());
    knots.push_back(given.back());
  } else {
    failKnots(where, "expected " + std::to_string(full) + " knots (or " +
                         std::to_string(shortForm) + " in the short form) for " +
                         std::to_string(count) + " control points of degree " +
                         std::to_string(p) + ", got " + std::to_string(given.size()));
  }
  for (size_t i = 0; i < given.size(); ++i)
    if (!std::isfinite(given[i]))
      failKnots(where + "/" + std::to_string(i), "knot is not a finite number");
  for (size_t i = 1; i < given.size(); ++i)
    if (given[i] < given[i - 1])
      failKnots(where + "/" + std::to_string(i), "knots must not decrease");
  const double lo = knots.front(), hi = knots.back();
  if (!(hi > lo)) failKnots(where, "knot vector spans nothing (first knot equals last)");
  // Spans narrower than this would make the basis derivatives overflow.
  const double min_span = kMinRelativeKnotSpan * (hi - lo);
  if (hi - lo < kMinRelativeKnotSpan * std::max({1.0, std::fabs(lo), std::fabs(hi)}))
    failKnots(where, "knot vector spans too little for its magnitude");
  for (size_t i = 1; i < knots.size(); ++i)
    if (knots[i] > knots[i - 1] && knots[i] - knots[i - 1] < min_span)
      failKnots(where, "knots " + shortNumber(knots[i - 1]) + " and " + shortNumber(knots[i]) +
                           " are too close (a span narrower than 1e-9 of the knot range)");
  for (int i = 0; i <= p; ++i)
    if (knots[i] != lo || knots[knots.size() - 1 - i] != hi)
      failKnots(where, "knot vector is not clamped: the end knots must repeat " +
                           std::to_string(p + 1) + " times (or " + std::to_string(p) +
                           " in the short form)");
  // Interior knots (indices p+1..n) must lie strictly inside the ends, and a multiplicity
  // above p would break the curve apart.
  const size_t n = static_cast<size_t>(count - 1);
  size_t run = 0;
  for (size_t i = p + 1; i <= n; ++i) {
    if (!(knots[i] > lo && knots[i] < hi))
      failKnots(where, "interior knot " + std::to_string(knots[i]) +
                           " must lie strictly between the end knots");
    run = (i > static_cast<size_t>(p + 1) && knots[i] == knots[i - 1]) ? run + 1 : 1;
    if (run > static_cast<size_t>(p))
      failKnots(where, "interior knot " + std::to_string(knots[i]) + " repeats more than " +
                           std::to_string(p) + " times (the degree)");
  }
  return knots;
}

}  // namespace fcd
