// The AVX-512F and AVX2 kernels of link_forces (see link_forces_wide.hpp).
// Only these functions are compiled for AVX-512F or AVX2 (target attributes),
// so the rest of the library still runs on any x86-64; callers check
// wide::available() or wide::avx2_available() first.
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

namespace {

// Four links per step, lane by lane the operations of add_links, but each
// link's pull is stored, (fx, fy) in its a end's slot and (-fx, -fy) in its b
// end's, instead of being summed: differences of links 0 and 2 in one vector
// and of 1 and 3 in another, one per 128-bit lane, so one unpack gives dx and
// dy in link order. Only "avx2" is enabled (no FMA), and contraction is off.
// Quick: the shortcuts of quick_pulls_avx2 (link_forces_wide.hpp).
template <bool Quick>
__attribute__((target("avx2"))) inline void pulls4(double k, std::size_t n, const std::uint32_t* xa,
                                                   const std::uint32_t* xb, const double* rest, const double* xy,
                                                   double* slots, const std::uint32_t* slot_a,
                                                   const std::uint32_t* slot_b) {
  const __m256d k4 = _mm256_set1_pd(k), zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
  for (std::size_t i = 0; i < n; i += 4) {
    const __m256d even = _mm256_insertf128_pd(
        _mm256_castpd128_pd256(_mm_sub_pd(_mm_loadu_pd(xy + xb[i]), _mm_loadu_pd(xy + xa[i]))),
        _mm_sub_pd(_mm_loadu_pd(xy + xb[i + 2]), _mm_loadu_pd(xy + xa[i + 2])), 1);
    const __m256d odd = _mm256_insertf128_pd(
        _mm256_castpd128_pd256(_mm_sub_pd(_mm_loadu_pd(xy + xb[i + 1]), _mm_loadu_pd(xy + xa[i + 1]))),
        _mm_sub_pd(_mm_loadu_pd(xy + xb[i + 3]), _mm_loadu_pd(xy + xa[i + 3])), 1);
    const __m256d dx = _mm256_unpacklo_pd(even, odd), dy = _mm256_unpackhi_pd(even, odd);
    const __m256d length = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
    const __m256d extension = _mm256_sub_pd(length, _mm256_loadu_pd(rest + i));
    __m256d fx, fy;
    if constexpr (Quick) {
      const __m256d per_length = _mm256_and_pd(_mm256_cmp_pd(length, zero, _CMP_NEQ_UQ),
                                               _mm256_div_pd(_mm256_mul_pd(k4, extension), length));
      fx = _mm256_mul_pd(dx, per_length);
      fy = _mm256_mul_pd(dy, per_length);
    } else {
      const __m256d magnitude = _mm256_andnot_pd(sign, _mm256_mul_pd(k4, extension));
      const __m256d force =
          _mm256_xor_pd(magnitude, _mm256_and_pd(_mm256_cmp_pd(extension, zero, _CMP_LT_OQ), sign));
      const __m256d per_length = _mm256_div_pd(force, length);
      const __m256d pulls = _mm256_and_pd(_mm256_cmp_pd(extension, zero, _CMP_NEQ_UQ),
                                          _mm256_cmp_pd(length, zero, _CMP_NEQ_UQ));
      fx = _mm256_and_pd(pulls, _mm256_mul_pd(dx, per_length));
      fy = _mm256_and_pd(pulls, _mm256_mul_pd(dy, per_length));
    }
    // (fx, fy) of links 0 and 2, and of 1 and 3, and their negations.
    const __m256d f_even = _mm256_unpacklo_pd(fx, fy), f_odd = _mm256_unpackhi_pd(fx, fy);
    const __m256d n_even = _mm256_xor_pd(f_even, sign), n_odd = _mm256_xor_pd(f_odd, sign);
    _mm_storeu_pd(slots + slot_a[i], _mm256_castpd256_pd128(f_even));
    _mm_storeu_pd(slots + slot_b[i], _mm256_castpd256_pd128(n_even));
    _mm_storeu_pd(slots + slot_a[i + 1], _mm256_castpd256_pd128(f_odd));
    _mm_storeu_pd(slots + slot_b[i + 1], _mm256_castpd256_pd128(n_odd));
    _mm_storeu_pd(slots + slot_a[i + 2], _mm256_extractf128_pd(f_even, 1));
    _mm_storeu_pd(slots + slot_b[i + 2], _mm256_extractf128_pd(n_even, 1));
    _mm_storeu_pd(slots + slot_a[i + 3], _mm256_extractf128_pd(f_odd, 1));
    _mm_storeu_pd(slots + slot_b[i + 3], _mm256_extractf128_pd(n_odd, 1));
  }
}

}  // namespace

__attribute__((target("avx2"))) void pulls_avx2(double k, std::size_t n, const std::uint32_t* xa,
                                                const std::uint32_t* xb, const double* rest, const double* xy,
                                                double* slots, const std::uint32_t* slot_a,
                                                const std::uint32_t* slot_b) {
  pulls4<false>(k, n, xa, xb, rest, xy, slots, slot_a, slot_b);
}

__attribute__((target("avx2"))) void quick_pulls_avx2(double k, std::size_t n, const std::uint32_t* xa,
                                                      const std::uint32_t* xb, const double* rest, const double* xy,
                                                      double* slots, const std::uint32_t* slot_a,
                                                      const std::uint32_t* slot_b) {
  pulls4<true>(k, n, xa, xb, rest, xy, slots, slot_a, slot_b);
}

// muscle_length's operations, lane by lane in its order.
__attribute__((target("avx2"))) std::size_t muscle_rests_avx2(std::size_t n, double sin_w, double cos_w,
                                                              double wave_amplitude, const double* amplitude,
                                                              const double* sin_phase, const double* cos_phase,
                                                              const double* rest, double* out) {
  const __m256d s4 = _mm256_set1_pd(sin_w), c4 = _mm256_set1_pd(cos_w), a4 = _mm256_set1_pd(wave_amplitude);
  const __m256d one = _mm256_set1_pd(1.0);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d s = _mm256_add_pd(_mm256_mul_pd(s4, _mm256_loadu_pd(cos_phase + i)),
                                    _mm256_mul_pd(c4, _mm256_loadu_pd(sin_phase + i)));
    const __m256d scale = _mm256_mul_pd(_mm256_mul_pd(a4, _mm256_loadu_pd(amplitude + i)), s);
    _mm256_storeu_pd(out + i, _mm256_mul_pd(_mm256_loadu_pd(rest + i), _mm256_add_pd(one, scale)));
  }
  return i;
}

namespace {

// One pair's sums over `count` entries from +0.0, entry by entry, each lane
// in its mass's order; Count > 0 unrolls it.
template <std::uint32_t Count>
__attribute__((target("avx2"))) inline __m256d pair_sum(const double* slots, std::uint32_t count) {
  __m256d total = _mm256_setzero_pd();
  if constexpr (Count > 0) {
#pragma GCC unroll 16
    for (std::uint32_t j = 0; j < Count; ++j) total = _mm256_add_pd(total, _mm256_loadu_pd(slots + 4 * j));
  } else {
    for (std::uint32_t j = 0; j < count; ++j) total = _mm256_add_pd(total, _mm256_loadu_pd(slots + 4 * j));
  }
  return total;
}

template <std::uint32_t Count>
__attribute__((target("avx2"))) inline void sum_run(std::uint32_t count, std::uint32_t pairs, const std::uint32_t*& mass,
                                                    const double*& slots, double* ax, double* ay, __m256d& nan) {
  for (std::uint32_t p = 0; p < pairs; ++p, mass += 2, slots += 4 * count) {
    const __m256d total = pair_sum<Count>(slots, count);
    nan = _mm256_or_pd(nan, _mm256_cmp_pd(total, total, _CMP_UNORD_Q));
    const __m128d first = _mm256_castpd256_pd128(total);
    _mm_store_sd(ax + mass[0], first);
    _mm_storeh_pd(ay + mass[0], first);
    if (mass[1] != link_forces_sum_order::no_mass) {
      const __m128d second = _mm256_extractf128_pd(total, 1);
      _mm_store_sd(ax + mass[1], second);
      _mm_storeh_pd(ay + mass[1], second);
    }
  }
}

}  // namespace

__attribute__((target("avx2"))) bool sum_pairs_avx2(const link_forces_sum_order& order, const double* slots,
                                                    double* ax, double* ay) {
  __m256d nan = _mm256_setzero_pd();
  const std::uint32_t* mass = order.mass.data();
  for (const link_forces_sum_order::run& r : order.runs) {
    switch (r.count) {
#define SODA_SUM_RUN(c) \
  case c:               \
    sum_run<c>(r.count, r.pairs, mass, slots, ax, ay, nan); \
    break;
      SODA_SUM_RUN(1)
      SODA_SUM_RUN(2)
      SODA_SUM_RUN(3)
      SODA_SUM_RUN(4)
      SODA_SUM_RUN(5)
      SODA_SUM_RUN(6)
      SODA_SUM_RUN(7)
      SODA_SUM_RUN(8)
      SODA_SUM_RUN(9)
      SODA_SUM_RUN(10)
      SODA_SUM_RUN(11)
      SODA_SUM_RUN(12)
#undef SODA_SUM_RUN
      default:
        sum_run<0>(r.count, r.pairs, mass, slots, ax, ay, nan);
    }
  }
  return _mm256_movemask_pd(nan) == 0;
}

__attribute__((target("avx2"))) std::size_t interleave_avx2(std::size_t n, const double* x, const double* y,
                                                            double* xy) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d px = _mm256_loadu_pd(x + i), py = _mm256_loadu_pd(y + i);
    // (x0, y0 | x2, y2) and (x1, y1 | x3, y3)
    const __m256d low = _mm256_unpacklo_pd(px, py), high = _mm256_unpackhi_pd(px, py);
    _mm256_storeu_pd(xy + 2 * i, _mm256_permute2f128_pd(low, high, 0x20));
    _mm256_storeu_pd(xy + 2 * i + 4, _mm256_permute2f128_pd(low, high, 0x31));
  }
  return i;
}

#else

std::size_t add_links(double, std::size_t, const std::uint32_t*, const std::uint32_t*, const double*, const double*,
                      double*) {
  return 0;
}

void pulls_avx2(double, std::size_t, const std::uint32_t*, const std::uint32_t*, const double*, const double*, double*,
                const std::uint32_t*, const std::uint32_t*) {}

void quick_pulls_avx2(double, std::size_t, const std::uint32_t*, const std::uint32_t*, const double*, const double*,
                      double*, const std::uint32_t*, const std::uint32_t*) {}

std::size_t muscle_rests_avx2(std::size_t, double, double, double, const double*, const double*, const double*,
                              const double*, double*) {
  return 0;
}

bool sum_pairs_avx2(const link_forces_sum_order&, const double*, double*, double*) { return true; }

std::size_t interleave_avx2(std::size_t, const double*, const double*, double*) { return 0; }

#endif

}  // namespace soda::classic::wide
