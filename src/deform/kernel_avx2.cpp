// The light kernel on AVX2, four lanes. This file alone is compiled with -mavx2 (never -mfma:
// no contraction, the operations of the scalar path); it is called only when the CPU has AVX2
// (kernel_simd.cpp). It includes no other inline code of the library that might then be shared
// with callers on older CPUs: kernel_lanes.h is in a namespace of its own, core/simd_avx2.h in
// an anonymous one, and the fallback sinCos is called out of line.
#include "deform/kernel_simd.h"

#if defined(__AVX2__)
#include "core/simd_avx2.h"

namespace fcd::kernel_detail {
namespace {

struct V : simd::Avx2 {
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
  // x, y, z of vertices 0 to 3 from p (x, y, z interleaved), and back.
  static void loadXYZ(const double* p, D& x, D& y, D& z) {
    const D m03 =
        _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loadu_pd(p + 6), 1);
    const D m14 =
        _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p + 2)), _mm_loadu_pd(p + 8), 1);
    const D m25 =
        _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p + 4)), _mm_loadu_pd(p + 10), 1);
    x = _mm256_shuffle_pd(m03, m14, 0xA);
    y = _mm256_shuffle_pd(m03, m25, 0x5);
    z = _mm256_shuffle_pd(m14, m25, 0xA);
  }
  static void storeXYZ(double* p, D x, D y, D z) {
    const D m03 = _mm256_shuffle_pd(x, y, 0x0), m14 = _mm256_shuffle_pd(z, x, 0xA),
            m25 = _mm256_shuffle_pd(y, z, 0xF);
    _mm256_storeu_pd(p, _mm256_permute2f128_pd(m03, m14, 0x20));
    _mm256_storeu_pd(p + 4, _mm256_permute2f128_pd(m25, m03, 0x30));
    _mm256_storeu_pd(p + 8, _mm256_permute2f128_pd(m14, m25, 0x31));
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
