#include "render/axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fcd {

Ticks niceTicks(double lo, double hi, int target) {
  constexpr double kLimit = 1e300;  // keeps hi - lo and the padding finite
  lo = std::clamp(std::isfinite(lo) ? lo : 0.0, -kLimit, kLimit);
  hi = std::clamp(std::isfinite(hi) ? hi : 1.0, lo, kLimit);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * magnitude;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw * (1 - 1e-9)) {
      step = m * magnitude;
      break;
    }
  }
  Ticks t;
  t.step = step;
  t.lo = lo;
  t.hi = hi;
  // The small tolerance keeps a tick that sits on an end of the range.
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (!(last - first < 1000)) return t;  // an underflowing step: no ticks rather than a hang
  for (double k = first; k <= last + 0.5; k += 1) t.values.push_back(k * step);
  return t;
}

std::string tickLabel(double value, double step) {
  if (std::abs(value) < step * 1e-6) value = 0;
  char buf[64];
  if (step >= 1e-4 && std::abs(value) < 1e6) {
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 10);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  } else {
    // Scientific, with the significant digits that tell neighbouring ticks apart.
    const double ratio = value == 0 ? 1 : std::abs(value) / step;
    const int digits = std::clamp(static_cast<int>(std::ceil(std::log10(ratio) + 1e-9)) + 1, 1, 15);
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  }
  return buf;
}

}  // namespace fcd
