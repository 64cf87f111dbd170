// Factor curves for tests, built from their description as a file would give it:
// test::curve({.degree = 1, .abscissas = {0, 1}, .values = {2, 3}}).
#pragma once

#include "nurbs/factor_curve.h"

namespace fcd::test {

inline FactorCurve curve(const CurveSpec& spec) {
  return FactorCurve::build(spec, "t.json: /c");
}

}  // namespace fcd::test
