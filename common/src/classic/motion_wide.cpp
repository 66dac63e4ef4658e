// The AVX-512F and AVX2 kernels of move_masses (motion_wide.hpp); only these
// functions are compiled for AVX-512F or AVX2 (no FMA). vminpd(p, m) is p < m ? p : m, as minpd and as the
// box's grow (a NaN never enters); likewise vmaxpd.
#include "motion_wide.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SODA_WIDE_MOTION 1
#endif

#include "soda/classic/ground.hpp"
#include "soda/classic/speed_limit.hpp"

namespace soda::classic::wide {

#ifdef SODA_WIDE_MOTION

namespace {

// limit_speed: above 10 gives 10, below -10 gives -10; NaN stays.
__attribute__((target("avx512f"))) inline __m512d limit(__m512d v, __m512d top, __m512d bottom) {
  v = _mm512_mask_mov_pd(v, _mm512_cmp_pd_mask(v, top, _CMP_GT_OQ), top);
  return _mm512_mask_mov_pd(v, _mm512_cmp_pd_mask(v, bottom, _CMP_LT_OQ), bottom);
}

// The lanes into one bound, with grow's strict comparison.
__attribute__((target("avx512f"))) inline void fold(__m512d v, double& bound, bool lower) {
  alignas(64) double lanes[8];
  _mm512_store_pd(lanes, v);
  for (const double l : lanes)
    if (lower ? l < bound : l > bound) bound = l;
}

// limit and fold for four lanes (AVX2).
__attribute__((target("avx2"))) inline __m256d limit4(__m256d v, __m256d top, __m256d bottom) {
  v = _mm256_blendv_pd(v, top, _mm256_cmp_pd(v, top, _CMP_GT_OQ));
  return _mm256_blendv_pd(v, bottom, _mm256_cmp_pd(v, bottom, _CMP_LT_OQ));
}

__attribute__((target("avx2"))) inline void fold4(__m256d v, double& bound, bool lower) {
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, v);
  for (const double l : lanes)
    if (lower ? l < bound : l > bound) bound = l;
}

}  // namespace

// Masked forms with an all-ones mask where GCC 12 would warn that the
// unmasked ones read an uninitialised pass-through vector.
__attribute__((target("avx512f"))) std::size_t move_masses(body& b) {
  constexpr __mmask8 all = 0xff;
  const std::size_t n = b.size();
  double *x = b.x.data(), *y = b.y.data(), *vx = b.vx.data(), *vy = b.vy.data();
  double *old_x = b.old_x.data(), *old_y = b.old_y.data(), *old_vx = b.old_vx.data(), *old_vy = b.old_vy.data();
  const double *ax = b.ax.data(), *ay = b.ay.data();
  const __m512d f = _mm512_set1_pd(b.friction), g = _mm512_set1_pd(b.gravity), zero = _mm512_setzero_pd();
  const __m512d top_speed = _mm512_set1_pd(speed_limit), bottom_speed = _mm512_set1_pd(0.0 - speed_limit);
  const __m512d reflection = _mm512_set1_pd(surface_reflection), friction = _mm512_set1_pd(surface_friction);
  const box sentinel{};
  __m512d left = _mm512_set1_pd(sentinel.left), right = _mm512_set1_pd(sentinel.right);
  __m512d bottom = _mm512_set1_pd(sentinel.bottom), top = _mm512_set1_pd(sentinel.top);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m512d vx0 = _mm512_loadu_pd(vx + i), vy0 = _mm512_loadu_pd(vy + i);
    const __m512d x0 = _mm512_loadu_pd(x + i), y0 = _mm512_loadu_pd(y + i);
    __m512d u = _mm512_add_pd(vx0, _mm512_loadu_pd(ax + i));
    u = _mm512_sub_pd(u, _mm512_mul_pd(u, f));
    __m512d w = _mm512_add_pd(vy0, _mm512_loadu_pd(ay + i));
    w = _mm512_sub_pd(w, _mm512_mul_pd(w, f));
    w = _mm512_sub_pd(w, g);
    w = limit(w, top_speed, bottom_speed);
    u = limit(u, top_speed, bottom_speed);
    const __m512d px = _mm512_add_pd(x0, u);
    __m512d py = _mm512_add_pd(y0, w);
    // apply_ground: at or below y = 0 the mass is put on it (+0.0), a
    // downward speed reflected, the horizontal one cut to a tenth.
    const __mmask8 grounded = _mm512_cmp_pd_mask(py, zero, _CMP_LE_OQ);
    w = _mm512_mask_mul_pd(w, grounded & _mm512_cmp_pd_mask(w, zero, _CMP_LT_OQ), w, reflection);
    py = _mm512_mask_mov_pd(py, grounded, zero);
    u = _mm512_mask_mul_pd(u, grounded, u, friction);
    _mm512_storeu_pd(old_vx + i, vx0);
    _mm512_storeu_pd(vx + i, u);
    _mm512_storeu_pd(old_vy + i, vy0);
    _mm512_storeu_pd(vy + i, w);
    _mm512_storeu_pd(old_x + i, x0);
    _mm512_storeu_pd(x + i, px);
    _mm512_storeu_pd(old_y + i, y0);
    _mm512_storeu_pd(y + i, py);
    left = _mm512_mask_min_pd(zero, all, px, left);
    right = _mm512_mask_max_pd(zero, all, px, right);
    bottom = _mm512_mask_min_pd(zero, all, py, bottom);
    top = _mm512_mask_max_pd(zero, all, py, top);
  }
  fold(left, b.bounds.left, true);
  fold(right, b.bounds.right, false);
  fold(bottom, b.bounds.bottom, true);
  fold(top, b.bounds.top, false);
  return i;
}

// Four masses per step, as move_masses above with AVX2's blends for its masks
// (blendv picks where the all-ones compare result is set).
__attribute__((target("avx2"))) std::size_t move_masses_avx2(body& b, std::size_t from) {
  const std::size_t n = b.size();
  double *x = b.x.data(), *y = b.y.data(), *vx = b.vx.data(), *vy = b.vy.data();
  double *old_x = b.old_x.data(), *old_y = b.old_y.data(), *old_vx = b.old_vx.data(), *old_vy = b.old_vy.data();
  const double *ax = b.ax.data(), *ay = b.ay.data();
  const __m256d f = _mm256_set1_pd(b.friction), g = _mm256_set1_pd(b.gravity), zero = _mm256_setzero_pd();
  const __m256d top_speed = _mm256_set1_pd(speed_limit), bottom_speed = _mm256_set1_pd(0.0 - speed_limit);
  const __m256d reflection = _mm256_set1_pd(surface_reflection), friction = _mm256_set1_pd(surface_friction);
  const box sentinel{};
  __m256d left = _mm256_set1_pd(sentinel.left), right = _mm256_set1_pd(sentinel.right);
  __m256d bottom = _mm256_set1_pd(sentinel.bottom), top = _mm256_set1_pd(sentinel.top);
  std::size_t i = from;
  for (; i + 4 <= n; i += 4) {
    const __m256d vx0 = _mm256_loadu_pd(vx + i), vy0 = _mm256_loadu_pd(vy + i);
    const __m256d x0 = _mm256_loadu_pd(x + i), y0 = _mm256_loadu_pd(y + i);
    __m256d u = _mm256_add_pd(vx0, _mm256_loadu_pd(ax + i));
    u = _mm256_sub_pd(u, _mm256_mul_pd(u, f));
    __m256d w = _mm256_add_pd(vy0, _mm256_loadu_pd(ay + i));
    w = _mm256_sub_pd(w, _mm256_mul_pd(w, f));
    w = _mm256_sub_pd(w, g);
    w = limit4(w, top_speed, bottom_speed);
    u = limit4(u, top_speed, bottom_speed);
    const __m256d px = _mm256_add_pd(x0, u);
    __m256d py = _mm256_add_pd(y0, w);
    // apply_ground: at or below y = 0 the mass is put on it (+0.0), a
    // downward speed reflected, the horizontal one cut to a tenth.
    const __m256d grounded = _mm256_cmp_pd(py, zero, _CMP_LE_OQ);
    w = _mm256_blendv_pd(w, _mm256_mul_pd(w, reflection),
                         _mm256_and_pd(grounded, _mm256_cmp_pd(w, zero, _CMP_LT_OQ)));
    py = _mm256_blendv_pd(py, zero, grounded);
    u = _mm256_blendv_pd(u, _mm256_mul_pd(u, friction), grounded);
    _mm256_storeu_pd(old_vx + i, vx0);
    _mm256_storeu_pd(vx + i, u);
    _mm256_storeu_pd(old_vy + i, vy0);
    _mm256_storeu_pd(vy + i, w);
    _mm256_storeu_pd(old_x + i, x0);
    _mm256_storeu_pd(x + i, px);
    _mm256_storeu_pd(old_y + i, y0);
    _mm256_storeu_pd(y + i, py);
    left = _mm256_min_pd(px, left);
    right = _mm256_max_pd(px, right);
    bottom = _mm256_min_pd(py, bottom);
    top = _mm256_max_pd(py, top);
  }
  fold4(left, b.bounds.left, true);
  fold4(right, b.bounds.right, false);
  fold4(bottom, b.bounds.bottom, true);
  fold4(top, b.bounds.top, false);
  return i;
}

#else

std::size_t move_masses(body&) { return 0; }
std::size_t move_masses_avx2(body&, std::size_t from) { return from; }

#endif

}  // namespace soda::classic::wide
