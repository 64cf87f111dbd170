// Two double lanes on SSE2 (the x86-64 baseline): the operations the lane kernels are written
// in (deform/kernel_lanes.h, nurbs/solve_lanes_impl.h), each one instruction or a fixed few, so
// that a lane computes what the scalar code computes. Include only where __SSE2__ is defined.
// The struct is in an anonymous namespace: each file that includes it has its own copy, so no
// inline function is ever shared between files compiled for different instruction sets.
#pragma once

#include <emmintrin.h>

namespace fcd::simd {
namespace {

struct Sse2 {
  using D = __m128d;
  static constexpr int N = 2;
  static D set1(double x) { return _mm_set1_pd(x); }
  static D load(const double* p) { return _mm_loadu_pd(p); }
  // From lanes just written one by one: built in registers (a wide load of narrow stores would
  // wait for them to retire).
  static D gather(const double* p) { return _mm_set_pd(p[1], p[0]); }
  static void store(double* p, D v) { _mm_storeu_pd(p, v); }
  static D add(D a, D b) { return _mm_add_pd(a, b); }
  static D sub(D a, D b) { return _mm_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm_mul_pd(a, b); }
  static D div(D a, D b) { return _mm_div_pd(a, b); }
  static D neg(D a) { return _mm_xor_pd(a, _mm_set1_pd(-0.0)); }
  static D abs(D a) { return _mm_andnot_pd(_mm_set1_pd(-0.0), a); }
  static D xorSign(D a, D sign) { return _mm_xor_pd(a, sign); }
  static D eq(D a, D b) { return _mm_cmpeq_pd(a, b); }
  static D gt(D a, D b) { return _mm_cmpgt_pd(a, b); }
  static D lt(D a, D b) { return _mm_cmplt_pd(a, b); }
  static D ge(D a, D b) { return _mm_cmpge_pd(a, b); }
  static D le(D a, D b) { return _mm_cmple_pd(a, b); }
  static D notLessEqual(D a, D b) { return _mm_cmpnle_pd(a, b); }  // true for NaN
  static D andm(D a, D b) { return _mm_and_pd(a, b); }
  static D andnot(D a, D b) { return _mm_andnot_pd(a, b); }  // ~a & b
  static D select(D mask, D a, D b) {
    return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
  }
  static int movemask(D m) { return _mm_movemask_pd(m); }
};

}  // namespace
}  // namespace fcd::simd
