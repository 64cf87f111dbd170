// Knot vectors for clamped NURBS factor curves.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fcd {

// A non-empty knot span is at least this fraction of the knot range (docs/robustness.md).
inline constexpr double kMinRelativeKnotSpan = 1e-9;

// The uniform clamped knot vector over [lo, hi] for |count| control points of degree |p|:
// p+1 copies of lo, evenly spaced interior knots, p+1 copies of hi (n+p+2 knots in all).
std::vector<double> uniformClampedKnots(int count, int p, double lo, double hi);

// Checks |given| knots for |count| control points of degree |p| and returns them in the full
// form (n+p+2 knots, ends repeated p+1 times). Accepts the full form and the paper's short form
// (n+p knots, ends repeated p times), which gains one more end knot at each side.
// Throws fcd::Error (DataInvalid) naming |where| when the vector is not clamped, decreases,
// has an interior knot of multiplicity above p, spans nothing, or has a span narrower than
// kMinRelativeKnotSpan of its range.
std::vector<double> clampedKnots(const std::vector<double>& given, int count, int p,
                                 const std::string& where);

}  // namespace fcd
