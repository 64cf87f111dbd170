// The lane solve on SSE2, two lanes (the x86-64 baseline).
#include "nurbs/solve_lanes.h"

#if defined(__SSE2__)
#include "core/simd_sse2.h"

namespace fcd::solve_detail {
namespace {

using V = simd::Sse2;

}  // namespace
}  // namespace fcd::solve_detail

#define FCD_SOLVE_NS sse2
#include "nurbs/solve_lanes_impl.h"

namespace fcd::solve_detail {
SolveLanesFn sse2Lanes() {
  return &sse2::lanes;
}
}  // namespace fcd::solve_detail

#else
namespace fcd::solve_detail {
SolveLanesFn sse2Lanes() {
  return nullptr;
}
}  // namespace fcd::solve_detail
#endif
