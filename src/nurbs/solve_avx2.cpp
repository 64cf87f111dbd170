// The lane solve on AVX2, four lanes. This file alone is compiled with -mavx2 (never
// -mfma: no contraction) and runs only where the CPU has AVX2 (solveLanes).
#include "nurbs/solve_lanes.h"

#if defined(__AVX2__)
#include "core/simd_avx2.h"

namespace fcd::solve_detail {
namespace {

using V = simd::Avx2;

}  // namespace
}  // namespace fcd::solve_detail

#define FCD_SOLVE_NS avx2
#include "nurbs/solve_lanes_impl.h"

namespace fcd::solve_detail {
SolveLanesFn avx2Lanes() {
  return &avx2::lanes;
}
}  // namespace fcd::solve_detail

#else
namespace fcd::solve_detail {
SolveLanesFn avx2Lanes() {
  return nullptr;
}
}  // namespace fcd::solve_detail
#endif
