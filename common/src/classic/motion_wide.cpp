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

// The lanes into one bound. Lanes are never NaN (vminpd and vmaxpd keep the
// bound when p is NaN), so a tree of vminpd gives a value that compares as
// grow's strict fold in lane order would; only +0.0 and -0.0 tie with
// different bits, which move_masses rebuilds in order.
template <bool Lower>
__attribute__((target("avx2"))) inline void fold4(__m256d v, double& bound) {
  const __m256d halves = _mm256_permute2f128_pd(v, v, 1);
  const __m256d two = Lower ? _mm256_min_pd(v, halves) : _mm256_max_pd(v, halves);
  const __m256d one = Lower ? _mm256_min_pd(two, _mm256_permute_pd(two, 1)) : _mm256_max_pd(two, _mm256_permute_pd(two, 1));
  const double l = _mm256_cvtsd_f64(one);
  if (Lower ? l < bound : l > bound) bound = l;
}

// One step of move_masses_avx2 for masses i to i + 3: the moved vx, vy, x, y
// and their old values, and the box grown over the moved positions.
struct moved4 {
  __m256d vx0, u, vy0, w, x0, px, y0, py;
};

// The body's arrays, read once: the stores (may_alias) would otherwise make
// the compiler reload each pointer after every store.
struct arrays {
  double *x, *y, *vx, *vy, *old_x, *old_y, *old_vx, *old_vy;
  const double *ax, *ay;
};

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
__attribute__((target("avx2"))) inline moved4 move4(const arrays& b, std::size_t i, __m256d f, __m256d g) {
  const __m256d zero = _mm256_setzero_pd();
  const __m256d top_speed = _mm256_set1_pd(speed_limit), bottom_speed = _mm256_set1_pd(0.0 - speed_limit);
  const __m256d reflection = _mm256_set1_pd(surface_reflection), friction = _mm256_set1_pd(surface_friction);
  moved4 m;
  m.vx0 = _mm256_loadu_pd(b.vx + i);
  m.vy0 = _mm256_loadu_pd(b.vy + i);
  m.x0 = _mm256_loadu_pd(b.x + i);
  m.y0 = _mm256_loadu_pd(b.y + i);
  __m256d u = _mm256_add_pd(m.vx0, _mm256_loadu_pd(b.ax + i));
  u = _mm256_sub_pd(u, _mm256_mul_pd(u, f));
  __m256d w = _mm256_add_pd(m.vy0, _mm256_loadu_pd(b.ay + i));
  w = _mm256_sub_pd(w, _mm256_mul_pd(w, f));
  w = _mm256_sub_pd(w, g);
  w = limit4(w, top_speed, bottom_speed);
  u = limit4(u, top_speed, bottom_speed);
  m.px = _mm256_add_pd(m.x0, u);
  __m256d py = _mm256_add_pd(m.y0, w);
  // apply_ground: at or below y = 0 the mass is put on it (+0.0), a
  // downward speed reflected, the horizontal one cut to a tenth.
  const __m256d grounded = _mm256_cmp_pd(py, zero, _CMP_LE_OQ);
  m.w = _mm256_blendv_pd(w, _mm256_mul_pd(w, reflection), _mm256_and_pd(grounded, _mm256_cmp_pd(w, zero, _CMP_LT_OQ)));
  m.py = _mm256_blendv_pd(py, zero, grounded);
  m.u = _mm256_blendv_pd(u, _mm256_mul_pd(u, friction), grounded);
  return m;
}

__attribute__((target("avx2"))) inline void store4(const arrays& b, std::size_t i, const moved4& m) {
  _mm256_storeu_pd(b.old_vx + i, m.vx0);
  _mm256_storeu_pd(b.vx + i, m.u);
  _mm256_storeu_pd(b.old_vy + i, m.vy0);
  _mm256_storeu_pd(b.vy + i, m.w);
  _mm256_storeu_pd(b.old_x + i, m.x0);
  _mm256_storeu_pd(b.x + i, m.px);
  _mm256_storeu_pd(b.old_y + i, m.y0);
  _mm256_storeu_pd(b.y + i, m.py);
}

// Masses from `from` on, four per step. When at least four are left but not
// a multiple of four, the last four are moved first, from their unmoved
// values, and stored after the loop: the masses the loop moves too get the
// same values twice (a mass's move reads only its own values), and a box
// grown twice over a position is the same box.
__attribute__((target("avx2"))) std::size_t move_masses_avx2(body& bd, std::size_t from) {
  const std::size_t n = bd.size();
  const __m256d f = _mm256_set1_pd(bd.friction), g = _mm256_set1_pd(bd.gravity);
  const arrays b{bd.x.data(),      bd.y.data(),      bd.vx.data(),     bd.vy.data(), bd.old_x.data(),
                 bd.old_y.data(),  bd.old_vx.data(), bd.old_vy.data(), bd.ax.data(), bd.ay.data()};
  box& bounds = bd.bounds;
  const box sentinel{};
  __m256d left = _mm256_set1_pd(sentinel.left), right = _mm256_set1_pd(sentinel.right);
  __m256d bottom = _mm256_set1_pd(sentinel.bottom), top = _mm256_set1_pd(sentinel.top);
#define SODA_GROW(m)                   \
  left = _mm256_min_pd((m).px, left);    \
  right = _mm256_max_pd((m).px, right);  \
  bottom = _mm256_min_pd((m).py, bottom); \
  top = _mm256_max_pd((m).py, top)
  const bool last_four = n - from >= 4 && (n - from) % 4 != 0;
  moved4 last{};
  if (last_four) {
    last = move4(b, n - 4, f, g);
    SODA_GROW(last);
  }
  std::size_t i = from;
  for (; i + 4 <= n; i += 4) {
    const moved4 m = move4(b, i, f, g);
    store4(b, i, m);
    SODA_GROW(m);
  }
  if (last_four) {
    store4(b, n - 4, last);
    i = n;
  }
#undef SODA_GROW
  fold4<true>(left, bounds.left);
  fold4<false>(right, bounds.right);
  fold4<true>(bottom, bounds.bottom);
  fold4<false>(top, bounds.top);
  return i;
}

#else

std::size_t move_masses(body&) { return 0; }
std::size_t move_masses_avx2(body&, std::size_t from) { return from; }

#endif

}  // namespace soda::classic::wide
