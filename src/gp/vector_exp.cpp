#include "vector_exp.hpp"

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace safeite::gp::detail {
namespace {

constexpr double kMin = -708.0;
constexpr double kMax = 709.0;

#if defined(__SSE2__)
inline __m128d exp_packet(__m128d x) {
  const __m128d lo = _mm_set1_pd(kMin);
  const __m128d v = _mm_min_pd(_mm_max_pd(x, lo), _mm_set1_pd(kMax));
  // k = round(v / ln2) through the 1.5 * 2^52 shift; its low bits then hold k as an integer
  const __m128d shift = _mm_set1_pd(6755399441055744.0);
  const __m128d t = _mm_add_pd(_mm_mul_pd(v, _mm_set1_pd(1.4426950408889634074)), shift);
  const __m128d k = _mm_sub_pd(t, shift);
  const __m128d r = _mm_sub_pd(_mm_sub_pd(v, _mm_mul_pd(k, _mm_set1_pd(6.93147180369123816490e-01))),
                               _mm_mul_pd(k, _mm_set1_pd(1.90821492927058770002e-10)));
  const __m128d r2 = _mm_mul_pd(r, r);
  const __m128d r4 = _mm_mul_pd(r2, r2);
  const __m128d r8 = _mm_mul_pd(r4, r4);
  auto pair = [&](double a, double b) { return _mm_add_pd(_mm_set1_pd(a), _mm_mul_pd(_mm_set1_pd(b), r)); };
  const __m128d p01 = pair(1.0, 1.0), p23 = pair(1.0 / 2, 1.0 / 6), p45 = pair(1.0 / 24, 1.0 / 120),
                p67 = pair(1.0 / 720, 1.0 / 5040), p89 = pair(1.0 / 40320, 1.0 / 362880),
                pab = pair(1.0 / 3628800, 1.0 / 39916800), pcd = pair(1.0 / 479001600, 1.0 / 6227020800.0);
  const __m128d q0 = _mm_add_pd(p01, _mm_mul_pd(p23, r2));
  const __m128d q1 = _mm_add_pd(p45, _mm_mul_pd(p67, r2));
  const __m128d q2 = _mm_add_pd(p89, _mm_mul_pd(pab, r2));
  const __m128d s0 = _mm_add_pd(q0, _mm_mul_pd(q1, r4));
  const __m128d s1 = _mm_add_pd(q2, _mm_mul_pd(pcd, r4));
  const __m128d p = _mm_add_pd(s0, _mm_mul_pd(s1, r8));
  const __m128i bits = _mm_slli_epi64(_mm_add_epi64(_mm_castpd_si128(t), _mm_set1_epi64x(1023)), 52);
  return _mm_and_pd(_mm_mul_pd(p, _mm_castsi128_pd(bits)), _mm_cmpge_pd(x, lo));
}
#else
double exp_scalar(double x) { return x >= kMin ? std::exp(std::fmin(x, kMax)) : 0.0; }
#endif

}  // namespace

void exp_in_place(double* x, std::size_t n) {
  std::size_t i = 0;
#if defined(__SSE2__)
  // two independent vectors per step keep both pipelines busy
  for (; i + 4 <= n; i += 4) {
    const __m128d a = exp_packet(_mm_loadu_pd(x + i));
    const __m128d b = exp_packet(_mm_loadu_pd(x + i + 2));
    _mm_storeu_pd(x + i, a);
    _mm_storeu_pd(x + i + 2, b);
  }
  // the same arithmetic for the tail (and for single values), so that results never depend on position
  for (; i < n; ++i) {
    double pair[2] = {x[i], 0.0};
    _mm_storeu_pd(pair, exp_packet(_mm_loadu_pd(pair)));
    x[i] = pair[0];
  }
#else
  for (; i < n; ++i) x[i] = exp_scalar(x[i]);
#endif
}

}  // namespace safeite::gp::detail
