// Axis arithmetic for the plots: "nice" tick
// positions (steps of 1, 2 or 5 times a power of ten, as plotting libraries choose them).
#pragma once

#include <string>
#include <vector>

namespace fcd {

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
