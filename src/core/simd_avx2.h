// Four double lanes on AVX2: the operations of simd_sse2.h, four lanes wide. Include only in
// files compiled with -mavx2 (never -mfma: no contraction), which run only where the CPU has
// AVX2. The struct is in an anonymous namespace for the reason simd_sse2.h gives.
#pragma once

#include <immintrin.h>

namespace fcd::simd {
namespace {

struct Avx2 {
  using D = __m256d;
  static constexpr int N = 4;
  static D set1(double x) { return _mm256_set1_pd(x); }
  static D load(const double* p) { return _mm256_loadu_pd(p); }
  static D gather(const double* p) { return _mm256_set_pd(p[3], p[2], p[1], p[0]); }
  static void store(double* p, D v) { _mm256_storeu_pd(p, v); }
  static D add(D a, D b) { return _mm256_add_pd(a, b); }
  static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D div(D a, D b) { return _mm256_div_pd(a, b); }
  static D neg(D a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
  static D abs(D a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
  static D xorSign(D a, D sign) { return _mm256_xor_pd(a, sign); }
  static D eq(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
  static D gt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static D lt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static D ge(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
  static D le(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static D notLessEqual(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_NLE_UQ); }  // true for NaN
  static D andm(D a, D b) { return _mm256_and_pd(a, b); }
  static D andnot(D a, D b) { return _mm256_andnot_pd(a, b); }  // ~a & b
  static D select(D mask, D a, D b) { return _mm256_blendv_pd(b, a, mask); }
  static int movemask(D m) { return _mm256_movemask_pd(m); }
};

}  // namespace
}  // namespace fcd::simd
