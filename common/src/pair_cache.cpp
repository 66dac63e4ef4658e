#include "soda/pair_cache.hpp"

#include <algorithm>
#include <cmath>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "soda/swept_pairs.hpp"

namespace soda {

bool pair_cache::fits(const classic::body& b, const std::vector<aabb>& ref) {
  if (ref.size() != b.size()) return false;
  bool ok = true;
  // No early exit: the loop stays branch-free and the bodies are small.
  for (std::size_t i = 0; i < b.size(); ++i) {
    const aabb& r = ref[i];
    ok &= b.x[i] >= r.min_x && b.x[i] <= r.max_x && b.old_x[i] >= r.min_x && b.old_x[i] <= r.max_x;
    ok &= b.y[i] >= r.min_y && b.y[i] <= r.max_y && b.old_y[i] >= r.min_y && b.old_y[i] <= r.max_y;
  }
  return ok;
}

bool pair_cache::inside(const std::vector<aabb>& boxes, const std::vector<aabb>& ref) {
  if (ref.size() != boxes.size()) return false;
#ifdef __SSE2__
  // Per axis, (b.min >= r.min, r.max >= b.max) as one compare of
  // (b.min, r.max) with (r.min, b.max); false for NaN, as the scalar form.
  __m128d ok = _mm_castsi128_pd(_mm_set1_epi64x(-1));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const __m128d bx = _mm_loadu_pd(&boxes[i].min_x), by = _mm_loadu_pd(&boxes[i].min_y);
    const __m128d rx = _mm_loadu_pd(&ref[i].min_x), ry = _mm_loadu_pd(&ref[i].min_y);
    ok = _mm_and_pd(ok, _mm_cmpge_pd(_mm_move_sd(rx, bx), _mm_move_sd(bx, rx)));
    ok = _mm_and_pd(ok, _mm_cmpge_pd(_mm_move_sd(ry, by), _mm_move_sd(by, ry)));
  }
  return _mm_movemask_pd(ok) == 3;
#else
  bool ok = true;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const aabb& b = boxes[i];
    const aabb& r = ref[i];
    ok &= (b.min_x >= r.min_x) & (b.max_x <= r.max_x) & (b.min_y >= r.min_y) & (b.max_y <= r.max_y);
  }
  return ok;
#endif
}

void pair_cache::reference(const classic::body& b, std::vector<aabb>& ref) {
  ref.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i)
    ref[i] = {std::min(b.x[i], b.old_x[i]) - slack, std::max(b.x[i], b.old_x[i]) + slack,
              std::min(b.y[i], b.old_y[i]) - slack, std::max(b.y[i], b.old_y[i]) + slack};
}

bool pair_cache::holds(const classic::body& masses, const classic::body& links, pair_reach reach) const {
  const std::size_t n_links = links.springs.size() + links.muscles.size();
  return built_ && reach == reach_ && n_links == n_links_ && fits(masses, mass_ref_) && fits(links, link_end_ref_);
}

bool pair_cache::holds(const std::vector<aabb>& mass_boxes, const std::vector<aabb>& link_end_boxes,
                       std::size_t n_links, pair_reach reach) const {
  return built_ && reach == reach_ && n_links == n_links_ && inside(mass_boxes, mass_ref_) &&
         inside(link_end_boxes, link_end_ref_);
}

bool pair_cache::update(const classic::body& masses, const classic::body& links, pair_reach reach) {
  if (holds(masses, links, reach)) return false;
  rebuild(masses, links, reach);
  return true;
}

void pair_cache::rebuild(const classic::body& masses, const classic::body& links, pair_reach reach) {
  built_ = true;
  reach_ = reach;
  n_links_ = links.springs.size() + links.muscles.size();
  reference(masses, mass_ref_);
  reference(links, link_end_ref_);
  start_.assign(masses.size() + 1, 0);
  items_.clear();
  listed_.clear();
  if (masses.size() == 0 || n_links_ == 0) return;

  bool finite = true;
  for (const std::vector<aabb>* refs : {&mass_ref_, &link_end_ref_})
    for (const aabb& r : *refs)
      finite = finite && std::isfinite(r.min_x) && std::isfinite(r.max_x) && std::isfinite(r.min_y) &&
               std::isfinite(r.max_y);
  if (!finite) {
    // No grid over infinities or NaNs: every link is a candidate (and the
    // next update rebuilds, as a NaN fits no box).
    for (std::size_t i = 0; i < n_links_; ++i) listed_.push_back(static_cast<std::uint32_t>(i));
    for (std::size_t m = 0; m < masses.size(); ++m) {
      items_.insert(items_.end(), listed_.begin(), listed_.end());
      start_[m + 1] = static_cast<std::uint32_t>(items_.size());
    }
    return;
  }

  aabb e = mass_ref_[0];
  for (const aabb& r : mass_ref_) {
    e.min_x = std::min(e.min_x, r.min_x), e.max_x = std::max(e.max_x, r.max_x);
    e.min_y = std::min(e.min_y, r.min_y), e.max_y = std::max(e.max_y, r.max_y);
  }
  const bool bounded = reach == pair_reach::bounded;
  link_boxes_.resize(n_links_);
  include_.resize(n_links_);
  for (std::size_t i = 0; i < n_links_; ++i) {
    const classic::link& s = link_at(links, i);
    const aabb& pa = link_end_ref_[s.a];
    const aabb& pb = link_end_ref_[s.b];
    aabb& b = link_boxes_[i];
    b = {std::min(pa.min_x, pb.min_x), std::max(pa.max_x, pb.max_x), std::min(pa.min_y, pb.min_y),
         std::max(pa.max_y, pb.max_y)};
    // Links out of reach of every mass stay out of the grid.
    include_[i] = b.min_y <= e.max_y && b.max_y >= e.min_y && b.max_x >= e.min_x && (!bounded || b.min_x <= e.max_x);
  }
  grid_.build(link_boxes_, include_);
  mark_.assign(n_links_, 0);
  for (std::size_t m = 0; m < masses.size(); ++m) {
    const aabb& mb = mass_ref_[m];
    scratch_.clear();
    if (bounded)
      grid_.query(mb, scratch_);
    else
      grid_.query_right_of(mb.min_x, mb.min_y, mb.max_y, scratch_);
    // Most of what the grid returns fails the exact test, unpredictably:
    // every index is written and only those that pass are kept.
    const std::size_t first = items_.size();
    items_.resize(first + scratch_.size());
    std::uint32_t* kept = items_.data() + first;
    std::size_t n = 0;
    for (const std::uint32_t i : scratch_) {
      const aabb& b = link_boxes_[i];
      const bool meets = (b.max_x >= mb.min_x) & (b.min_y <= mb.max_y) & (b.max_y >= mb.min_y) &
                         (!bounded | (b.min_x <= mb.max_x));
      kept[n] = i;
      n += meets;
      mark_[i] |= static_cast<char>(meets);
    }
    items_.resize(first + n);
    std::sort(items_.begin() + static_cast<std::ptrdiff_t>(first), items_.end());
    start_[m + 1] = static_cast<std::uint32_t>(items_.size());
  }
  for (std::size_t i = 0; i < n_links_; ++i)
    if (mark_[i]) listed_.push_back(static_cast<std::uint32_t>(i));
}

}  // namespace soda
