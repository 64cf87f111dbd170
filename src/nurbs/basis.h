// B-spline basis functions after Piegl & Tiller, The NURBS Book (2nd ed.): A2.1 (FindSpan),
// A2.2 (BasisFuns) and A2.3 (DersBasisFuns, first derivative only).
#pragma once

#include <span>

namespace fcd {

inline constexpr int kMaxDegree = 5;

// Index i of the knot span [knots[i], knots[i+1]) holding t, for a clamped knot vector of
// n+p+2 knots (n+1 control points). t is clamped to the curve's domain; t at the right end
// returns the last non-empty span, n.
int findSpan(int n, int p, double t, std::span<const double> knots);

// The p+1 non-zero basis functions N[span-p..span] at t (values) and their first derivatives
// (slopes), written into |values| and |slopes| (each of size p+1; |slopes| may be empty).
void basisFunctions(int span, double t, int p, std::span<const double> knots,
                    std::span<double> values, std::span<double> slopes);

}  // namespace fcd
