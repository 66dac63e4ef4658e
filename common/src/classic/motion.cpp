// move_masses (motion.hpp). Masses move independently of each other, so eight
// (AVX-512F, motion_wide.hpp), four (AVX2, the same) or two (SSE2) are moved
// per step, each lane
// doing the scalar code's IEEE operations (its branches become masks); only
// the bounding box depends on the order, and it is rebuilt in order where the
// order could show (below).
#include "soda/classic/motion.hpp"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "motion_wide.hpp"
#include "soda/classic/ground.hpp"
#include "soda/classic/speed_limit.hpp"
#include "wide.hpp"

namespace soda::classic {

namespace {

// One mass, as the 2008 engine moves it.
inline void move_one(body& b, std::size_t i, double f, double g) {
  double vx = b.vx[i] + b.ax[i];
  vx = vx - vx * f;
  double vy = b.vy[i] + b.ay[i];
  vy = vy - vy * f;
  vy -= g;
  vy = limit_speed(vy);
  vx = limit_speed(vx);
  double px = b.x[i] + vx;
  double py = b.y[i] + vy;
  apply_ground(px, py, vx, vy);
  b.set_vx(i, vx);
  b.set_vy(i, vy);
  b.set_x(i, px);
  b.set_y(i, py);
}

// The masses from i on, two per step with SSE2, then one by one.
void move_rest(body& b, std::size_t i) {
  const double f = b.friction, g = b.gravity;
  const std::size_t n = b.size();
#ifdef __SSE2__
  double *x = b.x.data(), *y = b.y.data(), *vx = b.vx.data(), *vy = b.vy.data();
  double *old_x = b.old_x.data(), *old_y = b.old_y.data(), *old_vx = b.old_vx.data(), *old_vy = b.old_vy.data();
  const double *ax = b.ax.data(), *ay = b.ay.data();
  const __m128d f2 = _mm_set1_pd(f), g2 = _mm_set1_pd(g), zero = _mm_setzero_pd();
  const __m128d top_speed = _mm_set1_pd(speed_limit), bottom_speed = _mm_set1_pd(0.0 - speed_limit);
  const __m128d reflection = _mm_set1_pd(surface_reflection), friction = _mm_set1_pd(surface_friction);
  // limit_speed: above 10 gives 10, below -10 gives -10 (v > 0 decides
  // between the two, and is true exactly when v > 10 holds); NaN stays.
  const auto limit = [&](__m128d v) {
    const __m128d high = _mm_cmpgt_pd(v, top_speed), low = _mm_cmplt_pd(v, bottom_speed);
    const __m128d clamped = _mm_or_pd(_mm_and_pd(high, top_speed), _mm_and_pd(low, bottom_speed));
    return _mm_or_pd(_mm_andnot_pd(_mm_or_pd(high, low), v), clamped);
  };
  const auto pick = [](__m128d mask, __m128d yes, __m128d no) {
    return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no));
  };
  const box sentinel{};
  __m128d left = _mm_set1_pd(sentinel.left), right = _mm_set1_pd(sentinel.right);
  __m128d bottom = _mm_set1_pd(sentinel.bottom), top = _mm_set1_pd(sentinel.top);
  for (; i + 2 <= n; i += 2) {
    const __m128d vx0 = _mm_loadu_pd(vx + i), vy0 = _mm_loadu_pd(vy + i);
    const __m128d x0 = _mm_loadu_pd(x + i), y0 = _mm_loadu_pd(y + i);
    __m128d u = _mm_add_pd(vx0, _mm_loadu_pd(ax + i));
    u = _mm_sub_pd(u, _mm_mul_pd(u, f2));
    __m128d w = _mm_add_pd(vy0, _mm_loadu_pd(ay + i));
    w = _mm_sub_pd(w, _mm_mul_pd(w, f2));
    w = _mm_sub_pd(w, g2);
    w = limit(w);
    u = limit(u);
    const __m128d px = _mm_add_pd(x0, u);
    __m128d py = _mm_add_pd(y0, w);
    // apply_ground: at or below y = 0 the mass is put on it, a downward
    // speed reflected, the horizontal one cut to a tenth.
    const __m128d grounded = _mm_cmple_pd(py, zero);
    w = pick(_mm_and_pd(grounded, _mm_cmplt_pd(w, zero)), _mm_mul_pd(w, reflection), w);
    py = _mm_andnot_pd(grounded, py);
    u = pick(grounded, _mm_mul_pd(u, friction), u);
    _mm_storeu_pd(old_vx + i, vx0);
    _mm_storeu_pd(vx + i, u);
    _mm_storeu_pd(old_vy + i, vy0);
    _mm_storeu_pd(vy + i, w);
    _mm_storeu_pd(old_x + i, x0);
    _mm_storeu_pd(x + i, px);
    _mm_storeu_pd(old_y + i, y0);
    _mm_storeu_pd(y + i, py);
    // box::grow per lane: minpd(p, m) is p < m ? p : m, so a NaN never
    // enters, as in grow.
    left = _mm_min_pd(px, left);
    right = _mm_max_pd(px, right);
    bottom = _mm_min_pd(py, bottom);
    top = _mm_max_pd(py, top);
  }
  // The lanes' boxes, then the odd mass. Growing in another order gives the
  // same box unless two candidates compare equal with different bits, which
  // only +0.0 and -0.0 do; every y that is 0 is +0.0 (the ground puts any
  // y <= 0 at +0.0), so only an x bound at zero is rebuilt in order.
  double lanes[2];
  const auto fold = [&](__m128d v, double& bound, bool lower) {
    _mm_storeu_pd(lanes, v);
    for (const double l : lanes)
      if (lower ? l < bound : l > bound) bound = l;
  };
  box& bb = b.bounds;
  fold(left, bb.left, true);
  fold(right, bb.right, false);
  fold(bottom, bb.bottom, true);
  fold(top, bb.top, false);
#endif
  for (; i < n; ++i) {
    move_one(b, i, f, g);
    b.bounds.grow(b.x[i], b.y[i]);
  }
}

}  // namespace

void move_masses(body& b) {
  b.bounds.reset();
  const std::size_t n = b.size();
  std::size_t i = wide::available() ? wide::move_masses(b) : 0;
  if (wide::avx2_available()) i = wide::move_masses_avx2(b, i);
  if (i < n) move_rest(b, i);
  if (b.bounds.left == 0.0 || b.bounds.right == 0.0) {
    box in_order;
    for (std::size_t k = 0; k < n; ++k) in_order.grow(b.x[k], b.y[k]);
    b.bounds.left = in_order.left;
    b.bounds.right = in_order.right;
  }
}

}  // namespace soda::classic
