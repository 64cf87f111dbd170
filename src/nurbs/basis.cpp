#include "nurbs/basis.h"

#include <cassert>

namespace fcd {

int findSpan(int n, int p, double t, std::span<const double> knots) {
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

void basisFunctions(int span, double t, int p, std::span<const double> knots,
                    std::span<double> values, std::span<double> slopes) {
  assert(p >= 0 && p <= kMaxDegree);
  // ndu[j][r]: basis functions of degree j (upper triangle) and knot differences (lower).
  double ndu[kMaxDegree + 1][kMaxDegree + 1];
  double left[kMaxDegree + 1], right[kMaxDegree + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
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
  for (int j = 0; j <= p; ++j) values[j] = ndu[j][p];
  if (slopes.empty()) return;
  if (p == 0) {
    slopes[0] = 0.0;
    return;
  }
  // First derivative: N'_{i,p} = p (N_{i,p-1}/(u_{i+p}-u_i) - N_{i+1,p-1}/(u_{i+p+1}-u_{i+1})).
  for (int r = 0; r <= p; ++r) {
    double d = 0.0;
    if (r >= 1) d += ndu[r - 1][p - 1] / ndu[p][r - 1];
    if (r <= p - 1) d -= ndu[r][p - 1] / ndu[p][r];
    slopes[r] = p * d;
  }
}

}  // namespace fcd
