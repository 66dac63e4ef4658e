#include "soda/classic/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "soda/swept_pairs.hpp"
#include "wide.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SODA_WIDE_EXTENT 1
#endif

namespace soda::classic {

namespace {

constexpr double safe_range = 9000.0;

#ifndef __SSE2__
// False for NaN.
bool in_range_value(double v) { return std::abs(v) <= safe_range; }
#endif

constexpr double inf = std::numeric_limits<double>::infinity();
// Fails every list condition of either side, and the swept overlap.
constexpr aabb never{inf, -inf, inf, -inf};

bool overlaps(const aabb& b, const aabb& path) {
  return (b.max_x >= path.min_x) & (b.min_x <= path.max_x) & (b.max_y >= path.min_y) & (b.min_y <= path.max_y);
}

}  // namespace

void mass_boxes::compute(const body& b) {
  const std::size_t n = b.size();
  box.resize(n);
  if (n == 0) {
    in_range = true;
    return;
  }
  const double *x = b.x.data(), *old_x = b.old_x.data(), *y = b.y.data(), *old_y = b.old_y.data();
  aabb* out = box.data();
#ifdef __SSE2__
  // x and y side by side. std::min(p, q) is (q < p) ? q : p, which is what
  // minpd(q, p) computes (likewise max), NaNs and signed zeros included.
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff)), range = _mm_set1_pd(safe_range);
  __m128d ok = _mm_castsi128_pd(_mm_set1_epi64x(-1));
  const __m128d first_now = _mm_set_pd(y[0], x[0]), first_old = _mm_set_pd(old_y[0], old_x[0]);
  __m128d e_lo = _mm_min_pd(first_old, first_now), e_hi = _mm_max_pd(first_old, first_now);
  for (std::size_t i = 0; i < n; ++i) {
    const __m128d now = _mm_set_pd(y[i], x[i]), old = _mm_set_pd(old_y[i], old_x[i]);
    // |v| <= 9000 is false for NaN.
    ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmple_pd(_mm_and_pd(now, abs_mask), range),
                                   _mm_cmple_pd(_mm_and_pd(old, abs_mask), range)));
    const __m128d lo = _mm_min_pd(old, now), hi = _mm_max_pd(old, now);
    _mm_storeu_pd(&out[i].min_x, _mm_unpacklo_pd(lo, hi));
    _mm_storeu_pd(&out[i].min_y, _mm_unpackhi_pd(lo, hi));
    e_lo = _mm_min_pd(lo, e_lo);
    e_hi = _mm_max_pd(hi, e_hi);
  }
  in_range = _mm_movemask_pd(ok) == 3;
  _mm_storeu_pd(&extent.min_x, _mm_unpacklo_pd(e_lo, e_hi));
  _mm_storeu_pd(&extent.min_y, _mm_unpackhi_pd(e_lo, e_hi));
#else
  bool ok = true;
  aabb e{std::min(x[0], old_x[0]), std::max(x[0], old_x[0]), std::min(y[0], old_y[0]), std::max(y[0], old_y[0])};
  for (std::size_t i = 0; i < n; ++i) {
    const double x0 = x[i], x1 = old_x[i], y0 = y[i], y1 = old_y[i];
    ok &= in_range_value(x0) & in_range_value(x1) & in_range_value(y0) & in_range_value(y1);
    const aabb m{std::min(x0, x1), std::max(x0, x1), std::min(y0, y1), std::max(y0, y1)};
    out[i] = m;
    e = {std::min(e.min_x, m.min_x), std::max(e.max_x, m.max_x), std::min(e.min_y, m.min_y),
         std::max(e.max_y, m.max_y)};
  }
  in_range = ok;
  extent = e;
#endif
}

// compute()'s extent.min_x, in its order and with its selects: minpd(p, q)
// is p < q ? p : q, which is also std::min(q, p); likewise max.
double extent_min_x(const body& b) {
  const double *x = b.x.data(), *old_x = b.old_x.data();
  const auto min = [](double p, double q) { return p < q ? p : q; };
  double e = min(old_x[0], x[0]);
  for (std::size_t i = 0; i < b.size(); ++i) e = min(min(old_x[i], x[i]), e);
  return e;
}

double extent_max_x(const body& b) {
  const double *x = b.x.data(), *old_x = b.old_x.data();
  const auto max = [](double p, double q) { return p > q ? p : q; };
  double e = max(old_x[0], x[0]);
  for (std::size_t i = 0; i < b.size(); ++i) e = max(max(old_x[i], x[i]), e);
  return e;
}

namespace {

#ifdef SODA_WIDE_EXTENT
// The largest (Max) or smallest of x and old x over the masses, four lanes
// folded in any order: without NaN, maxpd and minpd pick a value that
// compares equal to the strict fold's (only +0.0 and -0.0 tie with different
// bits, and they compare equal), which is all swept_apart reads. False if
// some value is NaN.
template <bool Max>
__attribute__((target("avx2"))) inline void fold_extent(__m256d now, __m256d old, __m256d& e, __m256d& nan) {
  nan = _mm256_or_pd(nan, _mm256_cmp_pd(now, old, _CMP_UNORD_Q));
  e = Max ? _mm256_max_pd(_mm256_max_pd(old, now), e) : _mm256_min_pd(_mm256_min_pd(old, now), e);
}

template <bool Max>
__attribute__((target("avx2"))) bool extent_x_avx2(const body& b, double& out) {
  const std::size_t n = b.size();
  const double *x = b.x.data(), *old_x = b.old_x.data();
  __m256d e = _mm256_set1_pd(Max ? -inf : inf), nan = _mm256_setzero_pd();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) fold_extent<Max>(_mm256_loadu_pd(x + i), _mm256_loadu_pd(old_x + i), e, nan);
  if (i < n) {
    // The last masses again, overlapping: a repeat cannot change a min or max.
    const std::size_t last = n >= 4 ? n - 4 : 0;
    if (n >= 4) {
      fold_extent<Max>(_mm256_loadu_pd(x + last), _mm256_loadu_pd(old_x + last), e, nan);
    } else {
      for (; i < n; ++i) fold_extent<Max>(_mm256_set1_pd(x[i]), _mm256_set1_pd(old_x[i]), e, nan);
    }
  }
  if (_mm256_movemask_pd(nan) != 0) return false;
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, e);
  out = lanes[0];
  for (const double l : lanes) out = Max ? std::max(out, l) : std::min(out, l);
  return true;
}
#endif

}  // namespace

bool swept_apart(const body& left, const body& right) {
#ifdef SODA_WIDE_EXTENT
  double left_max = 0, right_min = 0;
  if (wide::avx2_available() && extent_x_avx2<true>(left, left_max) && extent_x_avx2<false>(right, right_min))
    return left_max < right_min;
#endif
  return extent_max_x(left) < extent_min_x(right);
}

void broad_phase::prepare(const body& left, const mass_boxes& left_box, const body& right,
                          const mass_boxes& right_box) {
  left_masses_.masses = &left_box;
  right_masses_.masses = &right_box;
  usable_ = left_box.in_range && right_box.in_range && left.size() > 0 && right.size() > 0;
  if (!usable_) return;
  // Both caches are rebuilt together, from the same positions, so their
  // reference boxes agree (roles swapped) and one check covers both.
  const std::size_t right_links = right.springs.size() + right.muscles.size();
  if (!left_masses_.cache.holds(left_box.box, right_box.box, right_links, pair_reach::bounded)) {
    left_masses_.cache.rebuild(left, right, pair_reach::bounded);
    right_masses_.cache.rebuild(right, left, pair_reach::unbounded_right);
  }
  // Every case, and the swept test, needs a link's left end at or left of a
  // left mass (so of the left model's extent), or its right end at or right
  // of a right mass: the other links can pass for no mass this frame.
  const double left_max = left_box.extent.max_x, right_min = right_box.extent.min_x;
  box_links(left_masses_, right, right_box, [left_max](const aabb& b) { return b.min_x <= left_max; });
  box_links(right_masses_, left, left_box, [right_min](const aabb& b) { return b.max_x >= right_min; });
}

template <class Reachable>
void broad_phase::box_links(direction& d, const body& links, const mass_boxes& link_box, Reachable reachable) {
  const std::size_t n = links.springs.size() + links.muscles.size();
  if (d.ends.size() != n) {
    d.ends.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const link& s = link_at(links, i);
      d.ends[i] = {static_cast<std::uint32_t>(s.a), static_cast<std::uint32_t>(s.b)};
    }
  }
  d.list_boxes.resize(n);
  d.out.resize(n);
  d.specials.clear();
  d.only_horizontal = true;
  // Locals, so the stores below are not taken to alias the inputs.
  const aabb* ends_box = link_box.box.data();
  const link_ends* ends = d.ends.data();
  aabb* boxes = d.list_boxes.data();
  for (std::size_t i = 0; i < n; ++i) {
    const aabb pa = ends_box[ends[i].a];
    const aabb pb = ends_box[ends[i].b];
    const aabb b{std::min(pa.min_x, pb.min_x), std::max(pa.max_x, pb.max_x), std::min(pa.min_y, pb.min_y),
                 std::max(pa.max_y, pb.max_y)};
    if (!reachable(b)) {
      boxes[i] = never;
      continue;
    }
    boxes[i] = b;
    // Any mix of reverted and unreverted ends may be live when the pair is
    // tested, so a link "may be" vertical if an end's x or old_x equals one of
    // the other's (the two values are its box's bounds), likewise horizontal.
    // Both need the ends' ranges to meet, which moving ends rarely do.
    const bool x_meet = (pa.min_x <= pb.max_x) & (pb.min_x <= pa.max_x);
    const bool y_meet = (pa.min_y <= pb.max_y) & (pb.min_y <= pa.max_y);
    if (!(x_meet | y_meet)) continue;
    std::uint8_t kind = 0;
    if ((pa.min_x == pb.min_x) | (pa.min_x == pb.max_x) | (pa.max_x == pb.min_x) | (pa.max_x == pb.max_x))
      kind |= may_be_vertical;
    if ((pa.min_y == pb.min_y) | (pa.min_y == pb.max_y) | (pa.max_y == pb.min_y) | (pa.max_y == pb.max_y))
      kind |= may_be_horizontal;
    if (!kind) continue;
    boxes[i] = never;
    if (d.specials.empty()) d.special_extent = b;
    d.special_extent = {std::min(d.special_extent.min_x, b.min_x), std::max(d.special_extent.max_x, b.max_x),
                        std::min(d.special_extent.min_y, b.min_y), std::max(d.special_extent.max_y, b.max_y)};
    d.specials.push_back({b, static_cast<std::uint32_t>(i), kind});
    d.only_horizontal &= kind == may_be_horizontal;
  }
  // Room for every mass's swept candidates: its list and every special.
  d.swept.resize(d.cache.total_listed() + d.masses->box.size() * d.specials.size());
  d.swept_start.resize(d.masses->box.size() + 1);
  d.swept_start[0] = 0;
}

// The conditions of docs/classic-rules.md, "The broad phase is exact", for a
// link that may be vertical or horizontal this frame.
template <mass_side Side>
bool broad_phase::passes_special(const special_link& s, const aabb& mb) {
  const aabb& b = s.box;
  const bool y_overlap = mb.min_y <= b.max_y && mb.max_y >= b.min_y;
  const bool horizontal = (s.kind & may_be_horizontal) && mb.min_y <= b.max_y;
  if (Side == mass_side::left) {
    if (b.min_x > mb.max_x) return false;  // every case needs the mass at or right of the left end
    const bool vertical = (s.kind & may_be_vertical) && mb.min_x <= b.max_x + speed_limit;
    return (y_overlap && mb.min_x <= b.max_x) || horizontal || vertical;
  }
  if (b.max_x < mb.min_x) return false;  // every case needs the mass at or left of the right end
  const bool vertical = (s.kind & may_be_vertical) && mb.max_x >= b.min_x - speed_limit;
  return y_overlap || horizontal || vertical;
}

template <mass_side Side>
std::span<const std::uint32_t> broad_phase::candidates(std::size_t m) {
  direction& d = Side == mass_side::left ? left_masses_ : right_masses_;
  // The box from the start of the pass: reverts only move a mass back to its
  // old copy, which the box already holds.
  const aabb mb = d.masses->box[m];
  const auto listed = d.cache.links_of(m);
  const std::size_t swept_at = d.swept_start[m];
  std::uint32_t* out = d.out.data();
  std::uint32_t* swept = d.swept.data() + swept_at;
  std::size_t n = 0, n_swept = 0;
  // Specials have `never` boxes here and are tested below, whatever the cache
  // holds: their conditions are not bounded by boxes. For the others a left
  // mass needs box overlap, which is also the swept condition; a right mass
  // needs y overlap and the link reaching its left edge.
  const aabb* boxes = d.list_boxes.data();
  for (const std::uint32_t i : listed) {
    const aabb& b = boxes[i];
    const bool y_overlap = (mb.min_y <= b.max_y) & (mb.max_y >= b.min_y);
    const bool reach = b.max_x >= mb.min_x;
    const bool below = b.min_x <= mb.max_x;
    out[n] = i;
    swept[n_swept] = i;
    if (Side == mass_side::left) {
      n += y_overlap & reach & below;
      n_swept += y_overlap & reach & below;
    } else {
      n += y_overlap & reach;
      n_swept += y_overlap & reach & below;
    }
  }
  // A horizontal-only special needs the mass's bottom at or below its top,
  // and (left) its left end at or left of the mass or (right) its right end
  // at or right of it; so does its swept test.
  const aabb& e = d.special_extent;
  const bool beyond = Side == mass_side::left ? mb.max_x < e.min_x : mb.min_x > e.max_x;
  const bool none_near = d.specials.empty() || (d.only_horizontal && (mb.min_y > e.max_y || beyond));
  if (none_near) {
    d.swept_start[m + 1] = static_cast<std::uint32_t>(swept_at + n_swept);
    return {out, n};
  }
  d.out_specials.clear();
  for (const special_link& s : d.specials) {
    if (passes_special<Side>(s, mb)) d.out_specials.push_back(s.index);
    swept[n_swept] = s.index;
    n_swept += overlaps(s.box, mb);
  }
  d.swept_start[m + 1] = static_cast<std::uint32_t>(swept_at + n_swept);
  if (d.out_specials.empty()) return {out, n};
  const std::size_t general = n;
  n += d.out_specials.size();
  // Merge from the back, in place: both parts are in index order and disjoint.
  std::size_t a = general, b = d.out_specials.size(), k = n;
  while (b > 0) out[--k] = (a > 0 && out[a - 1] > d.out_specials[b - 1]) ? out[--a] : d.out_specials[--b];
  return {out, n};
}

template std::span<const std::uint32_t> broad_phase::candidates<mass_side::left>(std::size_t);
template std::span<const std::uint32_t> broad_phase::candidates<mass_side::right>(std::size_t);

std::span<const std::uint32_t> broad_phase::swept_candidates(mass_side side, std::size_t m, bool recorded) {
  direction& d = side == mass_side::left ? left_masses_ : right_masses_;
  if (recorded) return {d.swept.data() + d.swept_start[m], d.swept.data() + d.swept_start[m + 1]};
  const aabb& path = d.masses->box[m];
  // At most every link once: listed ones that pass are not special.
  std::uint32_t* out = d.out.data();
  std::size_t n = 0;
  for (const std::uint32_t i : d.cache.links_of(m)) {
    out[n] = i;
    n += overlaps(d.list_boxes[i], path);
  }
  for (const special_link& s : d.specials) {
    out[n] = s.index;
    n += overlaps(s.box, path);
  }
  return {out, n};
}

}  // namespace soda::classic
