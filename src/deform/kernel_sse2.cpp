// The light kernel on SSE2, two lanes (the x86-64 baseline: no extra compiler flags).
#include "deform/kernel_simd.h"

#if defined(__SSE2__)
#include "core/simd_sse2.h"

namespace fcd::kernel_detail {
namespace {

struct V : simd::Sse2 {
  // All ones in lanes whose quadrant (the low bits of t) is odd.
  static D quadrantOdd(D t) {
    const __m128i one = _mm_set1_epi64x(1);
    const __m128i low = _mm_cmpeq_epi32(_mm_and_si128(_mm_castpd_si128(t), one), one);
    return _mm_castsi128_pd(_mm_shuffle_epi32(low, _MM_SHUFFLE(2, 2, 0, 0)));
  }
  // The sign bit set where sin is negated (q = 2, 3) and where cos is (q = 1, 2).
  static D quadrantSinSign(D t) {
    const __m128i q = _mm_castpd_si128(t);
    return _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(q, _mm_set1_epi64x(2)), 62));
  }
  static D quadrantCosSign(D t) {
    const __m128i q = _mm_add_epi64(_mm_castpd_si128(t), _mm_set1_epi64x(1));
    return _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(q, _mm_set1_epi64x(2)), 62));
  }
  // x, y, z of vertices 0, 1 from p (x, y, z interleaved), and back.
  static void loadXYZ(const double* p, D& x, D& y, D& z) {
    const D a = _mm_loadu_pd(p), b = _mm_loadu_pd(p + 2), c = _mm_loadu_pd(p + 4);
    x = _mm_shuffle_pd(a, b, 0x2);
    y = _mm_shuffle_pd(a, c, 0x1);
    z = _mm_shuffle_pd(b, c, 0x2);
  }
  static void storeXYZ(double* p, D x, D y, D z) {
    _mm_storeu_pd(p, _mm_shuffle_pd(x, y, 0x0));
    _mm_storeu_pd(p + 2, _mm_shuffle_pd(z, x, 0x2));
    _mm_storeu_pd(p + 4, _mm_shuffle_pd(y, z, 0x3));
  }
};

}  // namespace
}  // namespace fcd::kernel_detail

#define FCD_LANES_NS sse2
#include "deform/kernel_lanes.h"

namespace fcd::kernel_detail {

void deformLanesSse2(const LaneFrame& f, const double* rest, std::size_t begin, std::size_t n,
                     double* out) {
  sse2::deformLanes(f, rest, begin, n, out);
}

void sinCosLanesSse2(const double* x, std::size_t n, double* s, double* c) {
  sse2::sinCosLanes(x, n, s, c);
}

}  // namespace fcd::kernel_detail
#endif
