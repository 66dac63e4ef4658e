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

// add_one's (fx, fy), or +0.0 twice where it adds nothing, then their
// negations; true if fx or fy is NaN.
inline bool pull_one(double k, double rest, const double* pa, const double* pb, double* out) {
  const double dx = pb[0] - pa[0], dy = pb[1] - pa[1];
  const double length = std::sqrt(dx * dx + dy * dy);
  const double extension = length - rest;
  double fx = 0.0, fy = 0.0;
  if (extension != 0.0 && length != 0.0) {
    double force = std::abs(k * extension);
    if (extension < 0.0) force = -force;
    const double per_length = force / length;
    fx = dx * per_length;
    fy = dy * per_length;
  }
  out[0] = fx;
  out[1] = fy;
  out[2] = -fx;
  out[3] = -fy;
  return std::isnan(fx) || std::isnan(fy);
}

// Per mass, its links in summing order (springs then muscles, or muscles then
// springs, each by index). Masses are listed by how many links they have, so
// the loop over a mass's links runs the same number of times for every mass
// in a run (no mispredicted exits); within a mass the order is the 2008 one.
void order_sums(std::size_t masses, const std::vector<link>& first, std::size_t first_at,
                const std::vector<link>& second, std::size_t second_at, link_forces_sum_order& out) {
  std::vector<std::vector<std::pair<std::uint32_t, bool>>> per_mass(masses);
  const auto place = [&](const std::vector<link>& set, std::size_t at) {
    for (std::size_t i = 0; i < set.size(); ++i) {
      const auto index = static_cast<std::uint32_t>(at + i);
      per_mass[static_cast<std::size_t>(set[i].a)].push_back({index, false});
      per_mass[static_cast<std::size_t>(set[i].b)].push_back({index, true});
    }
  };
  place(first, first_at);
  place(second, second_at);
  std::vector<std::uint32_t> by_count(masses);
  for (std::size_t m = 0; m < masses; ++m) by_count[m] = static_cast<std::uint32_t>(m);
  std::stable_sort(by_count.begin(), by_count.end(),
                   [&](std::uint32_t p, std::uint32_t q) { return per_mass[p].size() < per_mass[q].size(); });
  out = {};
  for (const std::uint32_t m : by_count) {
    const auto count = static_cast<std::uint32_t>(per_mass[m].size());
    if (out.runs.empty() || out.runs.back().count != count) out.runs.push_back({count, 0});
    ++out.runs.back().masses;
    out.mass.push_back(m);
    for (const auto& [index, is_b] : per_mass[m]) {
      out.pull_at.push_back(4 * index + (is_b ? 2 : 0));
    }
  }
}

}  // namespace

link_forces::link_forces(const body& b) : wide_(wide::available()), avx2_(wide::avx2_available()) {
  copy_links(b.springs, springs_.a, springs_.b, springs_.rest);
  copy_links(b.muscles, muscles_.a, muscles_.b, muscles_.rest);
  for (const link& s : b.muscles) {
    muscle_amplitude_.push_back(s.amplitude);
    muscle_sin_phase_.push_back(s.sin_phase);
    muscle_cos_phase_.push_back(s.cos_phase);
  }
  muscle_rest_.resize(b.muscles.size());
  const std::size_t n_springs = b.springs.size();
  order_sums(b.size(), b.springs, 0, b.muscles, n_springs, sums_[1]);
  order_sums(b.size(), b.muscles, n_springs, b.springs, 0, sums_[0]);
  pull_.resize(4 * (b.springs.size() + b.muscles.size()));
}

void link_forces::apply(body& b, bool springs_first) {
  const std::size_t n = b.size();
  xy_.resize(2 * n);
  if (wide_) axy_.assign(2 * n, 0.0);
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
  if (!wide_) {
    bool unordered = false;
    pulls(b.k, springs_, springs_.rest.data(), pull_.data(), unordered);
    pulls(b.k, muscles_, muscle_rest_.data(), pull_.data() + 4 * springs_.rest.size(), unordered);
    if (unordered)
      sum_exactly(b, sums_[springs_first]);
    else
      sum(b, sums_[springs_first]);
    return;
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

void link_forces::pulls(double k, const link_set& s, const double* rest, double* out, bool& unordered) const {
  const std::size_t n = s.rest.size();
  const std::uint32_t* ia = s.a.data();
  const std::uint32_t* ib = s.b.data();
  const double* xy = xy_.data();
  std::size_t i = avx2_ ? wide::pulls_avx2(k, n, ia, ib, rest, xy, out, unordered) : 0;
#ifdef __SSE2__
  // add's two-lane loop, storing instead of summing.
  const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd(), k2 = _mm_set1_pd(k);
  __m128d nan = zero;
  for (; i + 2 <= n; i += 2) {
    const __m128d d0 = _mm_sub_pd(_mm_loadu_pd(xy + 2 * std::size_t{ib[i]}), _mm_loadu_pd(xy + 2 * std::size_t{ia[i]}));
    const __m128d d1 =
        _mm_sub_pd(_mm_loadu_pd(xy + 2 * std::size_t{ib[i + 1]}), _mm_loadu_pd(xy + 2 * std::size_t{ia[i + 1]}));
    const __m128d dx = _mm_unpacklo_pd(d0, d1), dy = _mm_unpackhi_pd(d0, d1);
    const __m128d length = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)));
    const __m128d extension = _mm_sub_pd(length, _mm_loadu_pd(rest + i));
    const __m128d magnitude = _mm_andnot_pd(sign, _mm_mul_pd(k2, extension));
    const __m128d force = _mm_xor_pd(magnitude, _mm_and_pd(_mm_cmplt_pd(extension, zero), sign));
    const __m128d per_length = _mm_div_pd(force, length);
    const __m128d pulls = _mm_and_pd(_mm_cmpneq_pd(extension, zero), _mm_cmpneq_pd(length, zero));
    const __m128d fx = _mm_and_pd(pulls, _mm_mul_pd(dx, per_length));
    const __m128d fy = _mm_and_pd(pulls, _mm_mul_pd(dy, per_length));
    nan = _mm_or_pd(nan, _mm_or_pd(_mm_cmpunord_pd(fx, fx), _mm_cmpunord_pd(fy, fy)));
    const __m128d f0 = _mm_unpacklo_pd(fx, fy), f1 = _mm_unpackhi_pd(fx, fy);
    _mm_storeu_pd(out + 4 * i, f0);
    _mm_storeu_pd(out + 4 * i + 2, _mm_xor_pd(f0, sign));
    _mm_storeu_pd(out + 4 * i + 4, f1);
    _mm_storeu_pd(out + 4 * i + 6, _mm_xor_pd(f1, sign));
  }
  unordered |= _mm_movemask_pd(nan) != 0;
#endif
  for (; i < n; ++i) unordered |= pull_one(k, rest[i], xy + 2 * ia[i], xy + 2 * ib[i], out + 4 * i);
}

// Each mass's sums, its links in order, from +0.0: a's += fx and b's -= fx,
// the very operations add performs on it. Here b's is sum + (-fx): IEEE 754
// defines x - y as x + (-y), so the two give the same bits for every x and
// y that is not NaN (a NaN's sign could differ: see sum_exactly).
void link_forces::sum(body& b, const sum_order& order) const {
  const std::uint32_t* mass = order.mass.data();
  const std::uint32_t* pull_at = order.pull_at.data();
  const double* pull = pull_.data();
  double *ax = b.ax.data(), *ay = b.ay.data();
  for (const sum_order::run& r : order.runs) {
    for (std::uint32_t k = 0; k < r.masses; ++k, ++mass, pull_at += r.count) {
#ifdef __SSE2__
      __m128d total = _mm_setzero_pd();
      for (std::uint32_t j = 0; j < r.count; ++j) total = _mm_add_pd(total, _mm_loadu_pd(pull + pull_at[j]));
      _mm_store_sd(ax + *mass, total);
      _mm_storeh_pd(ay + *mass, total);
#else
      double tx = 0.0, ty = 0.0;
      for (std::uint32_t j = 0; j < r.count; ++j) {
        tx += pull[pull_at[j]];
        ty += pull[pull_at[j] + 1];
      }
      ax[*mass] = tx;
      ay[*mass] = ty;
#endif
    }
  }
}

// sum() when some pull is NaN: the subtraction itself, so a NaN result has
// the sign bits the 2008 order gives it.
void link_forces::sum_exactly(body& b, const sum_order& order) const {
  const std::uint32_t* mass = order.mass.data();
  const std::uint32_t* pull_at = order.pull_at.data();
  const double* pull = pull_.data();
  for (const sum_order::run& r : order.runs) {
    for (std::uint32_t k = 0; k < r.masses; ++k, ++mass, pull_at += r.count) {
      double tx = 0.0, ty = 0.0;
      for (std::uint32_t j = 0; j < r.count; ++j) {
        // The entry points at (-fx, -fy) for a b end: fx is two doubles back.
        const std::uint32_t at = pull_at[j];
        if (at % 4 == 2) {
          tx -= pull[at - 2];
          ty -= pull[at - 1];
        } else {
          tx += pull[at];
          ty += pull[at + 1];
        }
      }
      b.ax[*mass] = tx;
      b.ay[*mass] = ty;
    }
  }
}

}  // namespace soda::classic
