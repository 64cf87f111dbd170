#include "nurbs/solve_lanes.h"

namespace fcd {

SolveLanesFn solveLanes(int lanes) {
#if FCD_SOLVE_LANES
  if (lanes == 2) return solve_detail::sse2Lanes();
  if (lanes == 4 && __builtin_cpu_supports("avx2")) return solve_detail::avx2Lanes();
#else
  (void)lanes;
#endif
  return nullptr;
}

}  // namespace fcd
