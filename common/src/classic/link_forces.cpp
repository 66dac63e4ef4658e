#include "soda/classic/link_forces.hpp"

#include <algorithm>
#include <cmath>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "link_forces_wide.hpp"
#include "wide.hpp"
#include "soda/classic/muscle_length.hpp"

namespace soda::classic {

namespace {

void copy_links(const std::vector<link>& from, std::vector<std::uint32_t>& a, std::vector<std::uint32_t>& b,
                std::vector<double>& rest) {
  for (const link& s : from) {
    a.push_back(static_cast<std::uint32_t>(s.a));
    b.push_back(static_cast<std::uint32_t>(s.b));
    rest.push_back(s.rest_length);
  }
}

// apply_spring_force for one link, from its ends' (x, y) pairs.
inline void add_one(double k, double rest, const double* pa, const double* pb, double* fa, double* fb) {
  const double dx = pb[0] - pa[0], dy = pb[1] - pa[1];
  // |x1 - x2|^2 is (x2 - x1)^2 bit for bit.
  const double length = std::sqrt(dx * dx + dy * dy);
  const double extension = length - rest;
  if (extension == 0.0 || length == 0.0) return;
  double force = std::abs(k * extension);
  if (extension < 0.0) force = -force;
  const double per_length = force / length;
  const double fx = dx * per_length, fy = dy * per_length;
  fa[0] += fx;
  fa[1] += fy;
  fb[0] -= fx;
  fb[1] -= fy;
}

}  // namespace

link_forces::link_forces(const body& b) : wide_(wide::available()) {
  copy_links(b.springs, springs_.a, springs_.b, springs_.rest);
  copy_links(b.muscles, muscles_.a, muscles_.b, muscles_.rest);
  for (const link& s : b.muscles) {
    muscle_amplitude_.push_back(s.amplitude);
    muscle_sin_phase_.push_back(s.sin_phase);
    muscle_cos_phase_.push_back(s.cos_phase);
  }
  muscle_rest_.resize(b.muscles.size());
}

void link_forces::apply(body& b, bool springs_first) {
  const std::size_t n = b.size();
  xy_.resize(2 * n);
  axy_.assign(2 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    xy_[2 * i] = b.x[i];
    xy_[2 * i + 1] = b.y[i];
  }
  // muscle_length(), term by term.
  const wave_angle w = wave_at(b);
  for (std::size_t i = 0; i < muscle_rest_.size(); ++i) {
    const double s = w.sin_w * muscle_cos_phase_[i] + w.cos_w * muscle_sin_phase_[i];
    muscle_rest_[i] = muscles_.rest[i] * (1.0 + b.wave_amplitude * muscle_amplitude_[i] * s);
  }
  if (springs_first) {
    add(b.k, springs_, springs_.rest.data());
    add(b.k, muscles_, muscle_rest_.data());
  } else {
    add(b.k, muscles_, muscle_rest_.data());
    add(b.k, springs_, springs_.rest.data());
  }
  for (std::size_t i = 0; i < n; ++i) {
    b.ax[i] = axy_[2 * i];
    b.ay[i] = axy_[2 * i + 1];
  }
}

void link_forces::add(double k, const link_set& s, const double* rest) {
  const std::size_t n = s.rest.size();
  const std::uint32_t* ia = s.a.data();
  const std::uint32_t* ib = s.b.data();
  const double* xy = xy_.data();
  double* f = axy_.data();
  std::size_t i = wide_ ? wide::add_links(k, n, ia, ib, rest, xy, f) : 0;
#ifdef __SSE2__
  // Two links per step, lane by lane the operations of add_one; its early
  // return becomes a zero mask. cmpneq is true for NaN, as != is.
  const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd(), k2 = _mm_set1_pd(k);
  for (; i + 2 <= n; i += 2) {
    const std::size_t a0 = 2 * std::size_t{ia[i]}, b0 = 2 * std::size_t{ib[i]};
    const std::size_t a1 = 2 * std::size_t{ia[i + 1]}, b1 = 2 * std::size_t{ib[i + 1]};
    const __m128d d0 = _mm_sub_pd(_mm_loadu_pd(xy + b0), _mm_loadu_pd(xy + a0));
    const __m128d d1 = _mm_sub_pd(_mm_loadu_pd(xy + b1), _mm_loadu_pd(xy + a1));
    const __m128d dx = _mm_unpacklo_pd(d0, d1), dy = _mm_unpackhi_pd(d0, d1);
    const __m128d length = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)));
    const __m128d extension = _mm_sub_pd(length, _mm_loadu_pd(rest + i));
    const __m128d magnitude = _mm_andnot_pd(sign, _mm_mul_pd(k2, extension));
    const __m128d force = _mm_xor_pd(magnitude, _mm_and_pd(_mm_cmplt_pd(extension, zero), sign));
    const __m128d per_length = _mm_div_pd(force, length);
    const __m128d pulls = _mm_and_pd(_mm_cmpneq_pd(extension, zero), _mm_cmpneq_pd(length, zero));
    const __m128d fx = _mm_and_pd(pulls, _mm_mul_pd(dx, per_length));
    const __m128d fy = _mm_and_pd(pulls, _mm_mul_pd(dy, per_length));
    // Back to (fx, fy) per link, summed in link order: a's += then b's -=.
    const __m128d f0 = _mm_unpacklo_pd(fx, fy), f1 = _mm_unpackhi_pd(fx, fy);
    _mm_storeu_pd(f + a0, _mm_add_pd(_mm_loadu_pd(f + a0), f0));
    _mm_storeu_pd(f + b0, _mm_sub_pd(_mm_loadu_pd(f + b0), f0));
    _mm_storeu_pd(f + a1, _mm_add_pd(_mm_loadu_pd(f + a1), f1));
    _mm_storeu_pd(f + b1, _mm_sub_pd(_mm_loadu_pd(f + b1), f1));
  }
#endif
  for (; i < n; ++i) add_one(k, rest[i], xy + 2 * ia[i], xy + 2 * ib[i], f + 2 * ia[i], f + 2 * ib[i]);
}

}  // namespace soda::classic
