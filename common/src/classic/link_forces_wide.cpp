// The AVX-512F kernel of link_forces (see link_forces_wide.hpp). Only this
// function is compiled for AVX-512F (a target attribute), so the rest of the
// library still runs on any x86-64; callers check wide::available() first.
// Lane by lane it is link_forces.cpp's SSE2 loop: a link that exerts nothing
// adds +0.0 (a zero mask), the sign of the force is set by flipping a bit, as
// the scalar code's negation does, and != is the unordered compare (true for
// NaN).
#include "link_forces_wide.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SODA_WIDE_LINKS 1
#endif

namespace soda::classic::wide {

#ifdef SODA_WIDE_LINKS

namespace {

// The masked forms with an all-ones mask throughout: GCC 12 warns that the
// unmasked ones read an uninitialised pass-through vector.
constexpr __mmask8 all = 0xff;

// (x, y) of mass b minus (x, y) of mass a.
__attribute__((target("avx512f"))) inline __m128d diff(const double* xy, std::uint32_t a, std::uint32_t b) {
  return _mm_sub_pd(_mm_loadu_pd(xy + 2 * std::size_t{b}), _mm_loadu_pd(xy + 2 * std::size_t{a}));
}

// Four pairs as the four 128-bit lanes of one vector, p0 lowest.
__attribute__((target("avx512f"))) inline __m512d pack(__m128d p0, __m128d p1, __m128d p2, __m128d p3) {
  const __m512 low = _mm512_castps128_ps512(_mm_castpd_ps(p0));
  const __m512 two = _mm512_mask_insertf32x4(low, 0xffff, low, _mm_castpd_ps(p1), 1);
  const __m512 three = _mm512_mask_insertf32x4(two, 0xffff, two, _mm_castpd_ps(p2), 2);
  return _mm512_castps_pd(_mm512_mask_insertf32x4(three, 0xffff, three, _mm_castpd_ps(p3), 3));
}

// 128-bit lane L of v (extractf32x4 is AVX-512F; the 64-bit form is not).
template <int L>
__attribute__((target("avx512f"))) inline __m128d lane(__m512d v) {
  return _mm_castps_pd(_mm512_mask_extractf32x4_ps(_mm_setzero_ps(), 0xf, _mm512_castpd_ps(v), L));
}

__attribute__((target("avx512f"))) inline void add_pair(double* f, std::uint32_t a, std::uint32_t b, __m128d fab) {
  double* fa = f + 2 * std::size_t{a};
  _mm_storeu_pd(fa, _mm_add_pd(_mm_loadu_pd(fa), fab));
  double* fb = f + 2 * std::size_t{b};
  _mm_storeu_pd(fb, _mm_sub_pd(_mm_loadu_pd(fb), fab));
}

}  // namespace

__attribute__((target("avx512f"))) std::size_t add_links(double k, std::size_t n, const std::uint32_t* a,
                                                         const std::uint32_t* b, const double* rest,
                                                         const double* xy, double* f) {
  const __m512d k8 = _mm512_set1_pd(k), zero = _mm512_setzero_pd();
  const __m512i sign = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ULL));
  const __m512i magnitude_bits = _mm512_set1_epi64(0x7fffffffffffffffLL);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    // (x, y) differences b - a of links 0, 2, 4, 6 and of 1, 3, 5, 7, one per
    // 128-bit lane (gathers are microcoded on AMD and stall the loop).
    const __m512d even = pack(diff(xy, a[i], b[i]), diff(xy, a[i + 2], b[i + 2]), diff(xy, a[i + 4], b[i + 4]),
                              diff(xy, a[i + 6], b[i + 6]));
    const __m512d odd = pack(diff(xy, a[i + 1], b[i + 1]), diff(xy, a[i + 3], b[i + 3]),
                             diff(xy, a[i + 5], b[i + 5]), diff(xy, a[i + 7], b[i + 7]));
    const __m512d dx = _mm512_mask_unpacklo_pd(zero, all, even, odd);
    const __m512d dy = _mm512_mask_unpackhi_pd(zero, all, even, odd);
    const __m512d length = _mm512_mask_sqrt_pd(zero, all, _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)));
    const __m512d extension = _mm512_sub_pd(length, _mm512_loadu_pd(rest + i));
    const __m512i magnitude = _mm512_and_si512(_mm512_castpd_si512(_mm512_mul_pd(k8, extension)), magnitude_bits);
    const __mmask8 pushes = _mm512_cmp_pd_mask(extension, zero, _CMP_LT_OQ);
    const __m512d force = _mm512_castsi512_pd(_mm512_mask_xor_epi64(magnitude, pushes, magnitude, sign));
    const __m512d per_length = _mm512_div_pd(force, length);
    const __mmask8 pulls =
        _mm512_cmp_pd_mask(extension, zero, _CMP_NEQ_UQ) & _mm512_cmp_pd_mask(length, zero, _CMP_NEQ_UQ);
    const __m512d fx = _mm512_maskz_mul_pd(pulls, dx, per_length);
    const __m512d fy = _mm512_maskz_mul_pd(pulls, dy, per_length);
    // (fx, fy) of links 0, 2, 4, 6 and of 1, 3, 5, 7, one per 128-bit lane;
    // then summed in link order, a's += and b's -=, as the two-lane loop does.
    const __m512d f_even = _mm512_mask_unpacklo_pd(zero, all, fx, fy);
    const __m512d f_odd = _mm512_mask_unpackhi_pd(zero, all, fx, fy);
    add_pair(f, a[i], b[i], lane<0>(f_even));
    add_pair(f, a[i + 1], b[i + 1], lane<0>(f_odd));
    add_pair(f, a[i + 2], b[i + 2], lane<1>(f_even));
    add_pair(f, a[i + 3], b[i + 3], lane<1>(f_odd));
    add_pair(f, a[i + 4], b[i + 4], lane<2>(f_even));
    add_pair(f, a[i + 5], b[i + 5], lane<2>(f_odd));
    add_pair(f, a[i + 6], b[i + 6], lane<3>(f_even));
    add_pair(f, a[i + 7], b[i + 7], lane<3>(f_odd));
  }
  return i;
}

#else

std::size_t add_links(double, std::size_t, const std::uint32_t*, const std::uint32_t*, const double*, const double*,
                      double*) {
  return 0;
}

#endif

}  // namespace soda::classic::wide
