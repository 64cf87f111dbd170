// B-spline basis functions after Piegl & Tiller, The NURBS Book (2nd ed.): A2.1 (FindSpan),
// A2.2 (BasisFuns) and A2.3 (DersBasisFuns, first derivative only).
#pragma once

#include <cassert>
#include <span>

namespace fcd {

inline constexpr int kMaxDegree = 5;

// The p+1 non-zero basis functions N[span-p..span] at t (values) and their first derivatives
// (slopes), written into |values| and |slopes| (each of size p+1; |slopes| may be empty).
void basisFunctions(int span, double t, int p, std::span<const double> knots,
                    std::span<double> values, std::span<double> slopes);

// Index i of the knot span [knots[i], knots[i+1]) holding t, for a clamped knot vector of
// n+p+2 knots (n+1 control points). t is clamped to the curve's domain; t at the right end
// returns the last non-empty span, n.
// (Defined here, as the fixed-degree basis below, so that per-vertex loops inline them.)
inline int findSpan(int n, int p, double t, std::span<const double> knots) {
  assert(static_cast<int>(knots.size()) == n + p + 2);
  if (t >= knots[n + 1]) {
    // Right end: the last span with non-zero length.
    int span = n;
    while (span > p && knots[span] >= knots[span + 1]) --span;
    return span;
  }
  if (t <= knots[p]) {
    int span = p;
    while (span < n && knots[span + 1] <= knots[p]) ++span;
    return span;
  }
  int low = p, high = n + 1;
  int mid = (low + high) / 2;
  while (t < knots[mid] || t >= knots[mid + 1]) {
    if (t < knots[mid])
      high = mid;
    else
      low = mid;
    mid = (low + high) / 2;
  }
  return mid;
}

namespace basis_detail {

// A2.2/A2.3 for a fixed degree: the compiler unrolls the loops (the curve solve calls this a few
// times per vertex and key). The arithmetic is the same, in the same order, for every degree.
template <int P>
void basisFunctionsOf(int span, double t, const double* knots, double* values, double* slopes) {
  // ndu[j][r]: basis functions of degree j (upper triangle) and knot differences (lower).
  double ndu[P + 1][P + 1];
  double left[P + 1], right[P + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= P; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= P; ++j) values[j] = ndu[j][P];
  if (slopes == nullptr) return;
  if constexpr (P == 0) {
    slopes[0] = 0.0;
  } else {
    // First derivative: N'_{i,p} = p (N_{i,p-1}/(u_{i+p}-u_i) - N_{i+1,p-1}/(u_{i+p+1}-u_{i+1})).
    for (int r = 0; r <= P; ++r) {
      double d = 0.0;
      if (r >= 1) d += ndu[r - 1][P - 1] / ndu[P][r - 1];
      if (r <= P - 1) d -= ndu[r][P - 1] / ndu[P][r];
      slopes[r] = P * d;
    }
  }
}

}  // namespace basis_detail

}  // namespace fcd
