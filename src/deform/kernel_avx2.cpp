// The light kernel on AVX2, four lanes. This file alone is compiled with -mavx2 (never -mfma:
// no contraction, the operations of the scalar path); it is called only when the CPU has AVX2
// (kernel_simd.cpp). It includes no other inline code of the library that might then be shared
// with callers on older CPUs: kernel_lanes.h is in a namespace of its own, and the fallback
// sinCos is called out of line.
#include "deform/kernel_simd.h"

#if defined(__AVX2__)
#include <immintrin.h>

namespace fcd::kernel_detail {
namespace {

struct V {
  using D = __m256d;
  static constexpr int N = 4;
  static D set1(double x) { return _mm256_set1_pd(x); }
  static D load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, D v) { _mm256_storeu_pd(p, v); }
  static D add(D a, D b) { return _mm256_add_pd(a, b); }
  static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D neg(D a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
  static D abs(D a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
  static D xorSign(D a, D sign) { return _mm256_xor_pd(a, sign); }
  static D eq(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
  static D notLessEqual(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_NLE_UQ); }  // true for NaN
  static D select(D mask, D a, D b) { return _mm256_blendv_pd(b, a, mask); }
  static int movemask(D m) { return _mm256_movemask_pd(m); }
  static D quadrantOdd(D t) {
    const __m256i one = _mm256_set1_epi64x(1);
    return _mm256_castsi256_pd(
        _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_castpd_si256(t), one), one));
  }
  static D quadrantSinSign(D t) {
    const __m256i q = _mm256_castpd_si256(t);
    return _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_and_si256(q, _mm256_set1_epi64x(2)), 62));
  }
  static D quadrantCosSign(D t) {
    const __m256i q = _mm256_add_epi64(_mm256_castpd_si256(t), _mm256_set1_epi64x(1));
    return _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_and_si256(q, _mm256_set1_epi64x(2)), 62));
  }
  static D loadStrided3(const double* p) { return _mm256_set_pd(p[9], p[6], p[3], p[0]); }
  static void storeStrided3(double* p, D v) {
    const __m128d lo = _mm256_castpd256_pd128(v), hi = _mm256_extractf128_pd(v, 1);
    _mm_storel_pd(p, lo);
    _mm_storeh_pd(p + 3, lo);
    _mm_storel_pd(p + 6, hi);
    _mm_storeh_pd(p + 9, hi);
  }
};

}  // namespace
}  // namespace fcd::kernel_detail

#define FCD_LANES_NS avx2
#include "deform/kernel_lanes.h"

namespace fcd::kernel_detail {

void deformLanesAvx2(const LaneFrame& f, const double* rest, std::size_t begin, std::size_t n,
                     double* out) {
  avx2::deformLanes(f, rest, begin, n, out);
}

void sinCosLanesAvx2(const double* x, std::size_t n, double* s, double* c) {
  avx2::sinCosLanes(x, n, s, c);
}

}  // namespace fcd::kernel_detail
#endif
