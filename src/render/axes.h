// Axis arithmetic shared by the pictures: linear maps from data to pixels and "nice" tick
// positions (steps of 1, 2 or 5 times a power of ten, as plotting libraries choose them).
#pragma once

#include <string>
#include <vector>

namespace fcd {

// Maps [d0, d1] onto [p0, p1] linearly (p1 < p0 for a vertical axis that grows upwards).
struct LinearMap {
  double d0 = 0, d1 = 1, p0 = 0, p1 = 1;
  double operator()(double d) const { return p0 + (d - d0) * (p1 - p0) / (d1 - d0); }
};

struct Ticks {
  double lo = 0, hi = 1;  // the axis range
  double step = 0.2;
  std::vector<double> values;  // the multiples of step within [lo, hi]
};

// Ticks for data spanning [lo, hi] with about |target| intervals. An empty span (lo == hi) is
// widened around its value first. Requires finite lo <= hi and target >= 1.
Ticks niceTicks(double lo, double hi, int target);

// |value| as a tick label: as many decimals as |step| needs, "-0" printed as "0".
std::string tickLabel(double value, double step);

}  // namespace fcd
