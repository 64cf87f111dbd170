#include "anim/extend.h"

#include <cmath>

namespace fcd {

CurveSample evaluateExtended(const FactorCurve& curve, Extend mode, double s) {
  const double lo = curve.rangeMin(), hi = curve.rangeMax();
  if (mode == Extend::Hold || (s >= lo && s <= hi) || !(hi > lo)) return curve.evaluate(s);
  const double period = hi - lo;
  if (mode == Extend::Repeat) {
    double y = std::fmod(s - lo, period);
    if (y < 0) y += period;
    return curve.evaluate(lo + y);
  }
  double y = std::fmod(s - lo, 2 * period);
  if (y < 0) y += 2 * period;
  if (y <= period) return curve.evaluate(lo + y);
  const CurveSample c = curve.evaluate(hi - (y - period));
  return {c.value, -c.slope};
}

}  // namespace fcd
