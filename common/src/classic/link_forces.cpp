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

template <class Set>
void copy_links(const std::vector<link>& from, Set& to) {
  for (const link& s : from) {
    to.a.push_back(static_cast<std::uint32_t>(s.a));
    to.b.push_back(static_cast<std::uint32_t>(s.b));
    to.rest.push_back(s.rest_length);
  }
}

constexpr std::size_t padded(std::size_t links) { return (links + 3) / 4 * 4; }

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

// add_one's (fx, fy), or +0.0 twice where it adds nothing, at its a end's
// slot, and their negations at its b end's.
inline void pull_one(double k, double rest, const double* pa, const double* pb, double* at_a, double* at_b) {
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
  at_a[0] = fx;
  at_a[1] = fy;
  at_b[0] = -fx;
  at_b[1] = -fy;
}

// Per mass, its links in summing order (springs then muscles, or muscles then
// springs, each by index). Masses are listed by how many links they have, so
// the loop over a pair's entries runs the same number of times for every pair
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
  const std::size_t links = first.size() + second.size();
  out.slot_a.assign(links, 0);
  out.slot_b.assign(links, 0);
  std::uint32_t slot = 0;  // in doubles
  for (std::size_t k = 0; k < masses;) {
    const auto count = static_cast<std::uint32_t>(per_mass[by_count[k]].size());
    std::size_t end = k;
    while (end < masses && per_mass[by_count[end]].size() == count) ++end;
    out.runs.push_back({count, static_cast<std::uint32_t>((end - k + 1) / 2)});
    for (; k < end; k = std::min(k + 2, end)) {
      const std::uint32_t lanes[2] = {by_count[k], k + 1 < end ? by_count[k + 1] : link_forces_sum_order::no_mass};
      for (int lane = 0; lane < 2; ++lane) {
        out.mass.push_back(lanes[lane]);
        if (lanes[lane] == link_forces_sum_order::no_mass) continue;
        const auto& entries = per_mass[lanes[lane]];
        for (std::uint32_t j = 0; j < count; ++j) {
          const auto [index, is_b] = entries[j];
          (is_b ? out.slot_b : out.slot_a)[index] = slot + 4 * j + 2 * static_cast<std::uint32_t>(lane);
        }
      }
      slot += 4 * count;
    }
  }
  out.a_end_of.assign(slot / 2 + 1, link_forces_sum_order::no_mass);
  for (std::size_t i = 0; i < links; ++i) out.a_end_of[out.slot_b[i] / 2] = out.slot_a[i];
  out.slot_a.resize(padded(links), slot);
  out.slot_b.resize(padded(links), slot);
}

}  // namespace

link_forces::link_forces(const body& b) : wide_(wide::available()), avx2_(wide::avx2_available()) {
  copy_links(b.springs, springs_);
  copy_links(b.muscles, muscles_);
  for (const auto* set : {&b.springs, &b.muscles})
    for (const link& s : *set) {
      links_.xa.push_back(2 * static_cast<std::uint32_t>(s.a));
      links_.xb.push_back(2 * static_cast<std::uint32_t>(s.b));
      links_.rest.push_back(s.rest_length);
    }
  links_.count = links_.rest.size();
  links_.xa.resize(padded(links_.count), 0);
  links_.xb.resize(padded(links_.count), 0);
  links_.rest.resize(padded(links_.count), 0.0);
  for (const link& s : b.muscles) {
    muscle_amplitude_.push_back(s.amplitude);
    muscle_sin_phase_.push_back(s.sin_phase);
    muscle_cos_phase_.push_back(s.cos_phase);
  }
  const std::size_t n_springs = b.springs.size();
  order_sums(b.size(), b.springs, 0, b.muscles, n_springs, sums_[1]);
  order_sums(b.size(), b.muscles, n_springs, b.springs, 0, sums_[0]);
  // Lanes no link writes stay +0.0.
  for (int order = 0; order < 2; ++order) slots_[order].assign(2 * sums_[order].a_end_of.size(), 0.0);
}

void link_forces::apply(body& b, bool springs_first) {
  const std::size_t n = b.size();
  xy_.resize(2 * n);
  if (wide_) axy_.assign(2 * n, 0.0);
  std::size_t i = avx2_ ? wide::interleave_avx2(n, b.x.data(), b.y.data(), xy_.data()) : 0;
  for (; i < n; ++i) {
    xy_[2 * i] = b.x[i];
    xy_[2 * i + 1] = b.y[i];
  }
  // muscle_length(), term by term.
  const wave_angle w = wave_at(b);
  const std::size_t n_springs = springs_.rest.size(), n_muscles = muscles_.rest.size();
  double* muscle_rest = links_.rest.data() + n_springs;
  std::size_t m = avx2_ ? wide::muscle_rests_avx2(n_muscles, w.sin_w, w.cos_w, b.wave_amplitude,
                                                 muscle_amplitude_.data(), muscle_sin_phase_.data(),
                                                 muscle_cos_phase_.data(), muscles_.rest.data(), muscle_rest)
                        : 0;
  for (; m < n_muscles; ++m) {
    const double s = w.sin_w * muscle_cos_phase_[m] + w.cos_w * muscle_sin_phase_[m];
    muscle_rest[m] = muscles_.rest[m] * (1.0 + b.wave_amplitude * muscle_amplitude_[m] * s);
  }
  if (!wide_) {
    const sum_order& order = sums_[springs_first];
    double* slots = slots_[springs_first].data();
    // A NaN pull makes its mass's sum NaN, and a NaN sum without one (inf -
    // inf) sums the same either way; so when no sum is NaN the quick pulls
    // and sums were exact, and otherwise they are redone exactly.
    pulls(b.k, order, slots, false);
    if (sum(b, order, slots)) return;
    pulls(b.k, order, slots, true);
    sum_exactly(b, order, slots);
    return;
  }
  if (springs_first) {
    add(b.k, springs_, springs_.rest.data());
    add(b.k, muscles_, muscle_rest);
  } else {
    add(b.k, muscles_, muscle_rest);
    add(b.k, springs_, springs_.rest.data());
  }
  for (std::size_t j = 0; j < n; ++j) {
    b.ax[j] = axy_[2 * j];
    b.ay[j] = axy_[2 * j + 1];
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

// With AVX2 every link, padding included (its pull goes to a slot no sum
// reads), in one call; `exact` off takes the quick kernel where it may
// (link_forces_wide.hpp). Otherwise the real links only.
void link_forces::pulls(double k, const sum_order& order, double* slots, bool exact) const {
  const std::uint32_t* xa = links_.xa.data();
  const std::uint32_t* xb = links_.xb.data();
  const std::uint32_t* slot_a = order.slot_a.data();
  const std::uint32_t* slot_b = order.slot_b.data();
  const double* rest = links_.rest.data();
  const double* xy = xy_.data();
  if (avx2_) {
    const std::size_t all = links_.rest.size();
    // k * e is |k * e| with e's sign for every k >= 0 and e that is not NaN.
    if (!exact && k >= 0.0)
      wide::quick_pulls_avx2(k, all, xa, xb, rest, xy, slots, slot_a, slot_b);
    else
      wide::pulls_avx2(k, all, xa, xb, rest, xy, slots, slot_a, slot_b);
    return;
  }
  const std::size_t n = links_.count;
  std::size_t i = 0;
#ifdef __SSE2__
  // add's two-lane loop, storing instead of summing.
  const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd(), k2 = _mm_set1_pd(k);
  for (; i + 2 <= n; i += 2) {
    const __m128d d0 = _mm_sub_pd(_mm_loadu_pd(xy + xb[i]), _mm_loadu_pd(xy + xa[i]));
    const __m128d d1 = _mm_sub_pd(_mm_loadu_pd(xy + xb[i + 1]), _mm_loadu_pd(xy + xa[i + 1]));
    const __m128d dx = _mm_unpacklo_pd(d0, d1), dy = _mm_unpackhi_pd(d0, d1);
    const __m128d length = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)));
    const __m128d extension = _mm_sub_pd(length, _mm_loadu_pd(rest + i));
    const __m128d magnitude = _mm_andnot_pd(sign, _mm_mul_pd(k2, extension));
    const __m128d force = _mm_xor_pd(magnitude, _mm_and_pd(_mm_cmplt_pd(extension, zero), sign));
    const __m128d per_length = _mm_div_pd(force, length);
    const __m128d pulls = _mm_and_pd(_mm_cmpneq_pd(extension, zero), _mm_cmpneq_pd(length, zero));
    const __m128d fx = _mm_and_pd(pulls, _mm_mul_pd(dx, per_length));
    const __m128d fy = _mm_and_pd(pulls, _mm_mul_pd(dy, per_length));
    const __m128d f0 = _mm_unpacklo_pd(fx, fy), f1 = _mm_unpackhi_pd(fx, fy);
    _mm_storeu_pd(slots + slot_a[i], f0);
    _mm_storeu_pd(slots + slot_b[i], _mm_xor_pd(f0, sign));
    _mm_storeu_pd(slots + slot_a[i + 1], f1);
    _mm_storeu_pd(slots + slot_b[i + 1], _mm_xor_pd(f1, sign));
  }
#endif
  for (; i < n; ++i) pull_one(k, rest[i], xy + xa[i], xy + xb[i], slots + slot_a[i], slots + slot_b[i]);
}

// Each mass's sum, its links in order, from +0.0: a's += fx and b's -= fx,
// the very operations add performs on it. Here b's is sum + (-fx): IEEE 754
// defines x - y as x + (-y), so the two give the same bits for every x and
// y that is not NaN (a NaN's sign could differ: see sum_exactly). False if a
// sum is NaN.
bool link_forces::sum(body& b, const sum_order& order, const double* slots) const {
  if (avx2_) return wide::sum_pairs_avx2(order, slots, b.ax.data(), b.ay.data());
  const std::uint32_t* mass = order.mass.data();
  double *ax = b.ax.data(), *ay = b.ay.data();
  bool nan = false;
  for (const sum_order::run& r : order.runs) {
    for (std::uint32_t p = 0; p < r.pairs; ++p, mass += 2, slots += 4 * r.count) {
#ifdef __SSE2__
      __m128d first = _mm_setzero_pd(), second = _mm_setzero_pd();
      for (std::uint32_t j = 0; j < r.count; ++j) {
        first = _mm_add_pd(first, _mm_loadu_pd(slots + 4 * j));
        second = _mm_add_pd(second, _mm_loadu_pd(slots + 4 * j + 2));
      }
      nan |= _mm_movemask_pd(_mm_or_pd(_mm_cmpunord_pd(first, first), _mm_cmpunord_pd(second, second))) != 0;
      _mm_store_sd(ax + mass[0], first);
      _mm_storeh_pd(ay + mass[0], first);
      if (mass[1] != sum_order::no_mass) {
        _mm_store_sd(ax + mass[1], second);
        _mm_storeh_pd(ay + mass[1], second);
      }
#else
      for (int lane = 0; lane < 2; ++lane) {
        if (mass[lane] == sum_order::no_mass) continue;
        double tx = 0.0, ty = 0.0;
        for (std::uint32_t j = 0; j < r.count; ++j) {
          tx += slots[4 * j + 2 * lane];
          ty += slots[4 * j + 2 * lane + 1];
        }
        nan |= std::isnan(tx) || std::isnan(ty);
        ax[mass[lane]] = tx;
        ay[mass[lane]] = ty;
      }
#endif
    }
  }
  return !nan;
}

// sum() when some sum is NaN: the subtraction itself, so a NaN result has
// the sign bits the 2008 order gives it. A b end subtracts (fx, fy) from its
// link's a end slot.
void link_forces::sum_exactly(body& b, const sum_order& order, const double* slots) const {
  const std::uint32_t* mass = order.mass.data();
  std::size_t at = 0;  // the pair's first slot, in doubles
  for (const sum_order::run& r : order.runs) {
    for (std::uint32_t p = 0; p < r.pairs; ++p, mass += 2, at += 4 * r.count) {
      for (std::size_t lane = 0; lane < 2; ++lane) {
        if (mass[lane] == sum_order::no_mass) continue;
        double tx = 0.0, ty = 0.0;
        for (std::size_t j = 0; j < r.count; ++j) {
          const std::size_t slot = at + 4 * j + 2 * lane;
          const std::uint32_t a_end = order.a_end_of[slot / 2];
          if (a_end != sum_order::no_mass) {
            tx -= slots[a_end];
            ty -= slots[a_end + 1];
          } else {
            tx += slots[slot];
            ty += slots[slot + 1];
          }
        }
        b.ax[mass[lane]] = tx;
        b.ay[mass[lane]] = ty;
      }
    }
  }
}

}  // namespace soda::classic
