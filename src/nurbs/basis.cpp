#include "nurbs/basis.h"

#include <cassert>

namespace fcd {

void basisFunctions(int span, double t, int p, std::span<const double> knots,
                    std::span<double> values, std::span<double> slopes) {
  assert(p >= 0 && p <= kMaxDegree);
  static_assert(kMaxDegree == 5, "one case per degree below");
  double* const sl = slopes.empty() ? nullptr : slopes.data();
  const double* const k = knots.data();
  switch (p) {
    case 0:
      return basis_detail::basisFunctionsOf<0>(span, t, k, values.data(), sl);
    case 1:
      return basis_detail::basisFunctionsOf<1>(span, t, k, values.data(), sl);
    case 2:
      return basis_detail::basisFunctionsOf<2>(span, t, k, values.data(), sl);
    case 3:
      return basis_detail::basisFunctionsOf<3>(span, t, k, values.data(), sl);
    case 4:
      return basis_detail::basisFunctionsOf<4>(span, t, k, values.data(), sl);
    default:
      return basis_detail::basisFunctionsOf<5>(span, t, k, values.data(), sl);
  }
}

}  // namespace fcd
