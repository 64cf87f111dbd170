// Reading a key curve outside its range (description version 2, "extend"): the end value
// (the curve's own behaviour), the curve repeated with its range as the period, or repeated
// mirrored (period twice the range, the slope's sign flipped on the mirrored stretches).
#pragma once

#include "anim/animation.h"
#include "nurbs/factor_curve.h"

namespace fcd {

// |curve| at coordinate |s| under |mode|. Inside the range the curve is read directly.
CurveSample evaluateExtended(const FactorCurve& curve, Extend mode, double s);

}  // namespace fcd
