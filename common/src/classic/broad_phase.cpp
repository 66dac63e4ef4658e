#include "soda/classic/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace soda::classic {

namespace {

constexpr double safe_range = 9000.0;

bool in_range_value(double v) { return v >= -safe_range && v <= safe_range; }  // false for NaN

}  // namespace

void mass_boxes::compute(const body& b) {
  box.resize(b.size());
  in_range = true;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double x0 = b.x[i], x1 = b.old_x[i], y0 = b.y[i], y1 = b.old_y[i];
    in_range = in_range && in_range_value(x0) && in_range_value(x1) && in_range_value(y0) && in_range_value(y1);
    box[i] = {std::min(x0, x1), std::max(x0, x1), std::min(y0, y1), std::max(y0, y1)};
  }
  if (box.empty()) return;
  extent = box[0];
  for (const aabb& m : box) {
    extent.min_x = std::min(extent.min_x, m.min_x);
    extent.max_x = std::max(extent.max_x, m.max_x);
    extent.min_y = std::min(extent.min_y, m.min_y);
    extent.max_y = std::max(extent.max_y, m.max_y);
  }
}

void broad_phase::prepare(mass_side side, const body& masses, const mass_boxes& mass_box, const body& links,
                          const mass_boxes& link_box) {
  side_ = side;
  masses_ = &mass_box;
  usable_ = mass_box.in_range && link_box.in_range && masses.size() > 0;
  if (!usable_) return;
  const std::size_t n_springs = links.springs.size();
  const std::size_t n = n_springs + links.muscles.size();
  if (cache_.update(masses, links, side == mass_side::left ? pair_reach::bounded : pair_reach::unbounded_right)) {
    const auto listed = cache_.listed();
    const auto axis = cache_.maybe_axis_aligned();
    watched_.clear();
    std::set_union(listed.begin(), listed.end(), axis.begin(), axis.end(), std::back_inserter(watched_));
  }
  // Other links are in no list and cannot be special until the next rebuild:
  // their boxes and flags are never read.
  boxes_.resize(n);
  special_.resize(n);
  specials_.clear();
  for (const std::uint32_t i : watched_) {
    const link& s = i < n_springs ? links.springs[i] : links.muscles[i - n_springs];
    const aabb& pa = link_box.box[s.a];
    const aabb& pb = link_box.box[s.b];
    boxes_[i] = {std::min(pa.min_x, pb.min_x), std::max(pa.max_x, pb.max_x), std::min(pa.min_y, pb.min_y),
                 std::max(pa.max_y, pb.max_y)};
    // Any mix of reverted and unreverted ends may be live when the pair is
    // tested, so a link "may be" vertical or horizontal if any mix is.
    const double ax0 = links.x[s.a], ax1 = links.old_x[s.a], bx0 = links.x[s.b], bx1 = links.old_x[s.b];
    const double ay0 = links.y[s.a], ay1 = links.old_y[s.a], by0 = links.y[s.b], by1 = links.old_y[s.b];
    const bool maybe_vertical = ax0 == bx0 || ax0 == bx1 || ax1 == bx0 || ax1 == bx1;
    const bool maybe_horizontal = ay0 == by0 || ay0 == by1 || ay1 == by0 || ay1 == by1;
    special_[i] = maybe_vertical || maybe_horizontal;
    if (special_[i]) specials_.push_back(i);
  }
}

// The conditions of docs/classic-rules.md, "The broad phase is exact".
bool broad_phase::passes(std::size_t i, double mx0, double mx1, double my0, double my1) const {
  const aabb& b = boxes_[i];
  const bool y_overlap = my0 <= b.max_y && my1 >= b.min_y;
  if (side_ == mass_side::left) {
    if (b.min_x > mx1) return false;  // every case needs the mass at or right of the left end
    if (y_overlap && mx0 <= b.max_x) return true;
    if (!special_[i]) return false;
    const bool horizontal = my0 <= b.max_y;
    const bool vertical = mx0 <= b.max_x + speed_limit;
    return horizontal || vertical;
  }
  if (b.max_x < mx0) return false;  // every case needs the mass at or left of the right end
  if (y_overlap) return true;
  if (!special_[i]) return false;
  const bool horizontal = my0 <= b.max_y;
  const bool vertical = mx1 >= b.min_x - speed_limit;
  return horizontal || vertical;
}

std::span<const std::uint32_t> broad_phase::candidates(std::size_t m) {
  // The box from the start of the pass: reverts only move a mass back to its
  // old copy, which the box already holds.
  const aabb& mb = masses_->box[m];
  const double mx0 = mb.min_x, mx1 = mb.max_x, my0 = mb.min_y, my1 = mb.max_y;
  out_.clear();
  // Specials are skipped here and tested below, whatever the cache holds:
  // their conditions are not bounded by boxes.
  for (const std::uint32_t i : cache_.links_of(m))
    if (!special_[i] && passes(i, mx0, mx1, my0, my1)) out_.push_back(i);
  out_specials_.clear();
  for (const std::uint32_t i : specials_)
    if (passes(i, mx0, mx1, my0, my1)) out_specials_.push_back(i);
  if (out_specials_.empty()) return out_;
  const std::size_t general = out_.size();
  out_.resize(general + out_specials_.size());
  // Merge from the back, in place: both parts are in index order and disjoint.
  std::size_t a = general, b = out_specials_.size(), k = out_.size();
  while (b > 0) out_[--k] = (a > 0 && out_[a - 1] > out_specials_[b - 1]) ? out_[--a] : out_specials_[--b];
  return out_;
}

std::span<const std::uint32_t> broad_phase::swept_candidates(std::size_t m) {
  const aabb& path = masses_->box[m];
  const auto overlaps = [&](std::uint32_t i) {
    const aabb& b = boxes_[i];
    return b.max_x >= path.min_x && b.min_x <= path.max_x && b.max_y >= path.min_y && b.min_y <= path.max_y;
  };
  out_.clear();
  for (const std::uint32_t i : cache_.links_of(m))
    if (!special_[i] && overlaps(i)) out_.push_back(i);
  for (const std::uint32_t i : specials_)
    if (overlaps(i)) out_.push_back(i);
  return out_;
}

}  // namespace soda::classic
