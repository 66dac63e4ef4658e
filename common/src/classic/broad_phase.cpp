#include "soda/classic/broad_phase.hpp"

#include <algorithm>
#include <cmath>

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
  boxes_.resize(n);
  special_.assign(n, 0);
  in_grid_.assign(n, 0);
  specials_.clear();
  // Only links that some mass of the other model could pass go into the grid:
  // those near the masses' extent (and, for right masses, anywhere right of
  // its left edge, for the parity ray). Usually a small part of the model.
  const aabb& e = mass_box.extent;
  for (std::size_t i = 0; i < n; ++i) {
    const link& s = i < n_springs ? links.springs[i] : links.muscles[i - n_springs];
    const aabb& pa = link_box.box[s.a];
    const aabb& pb = link_box.box[s.b];
    aabb& b = boxes_[i];
    b = {std::min(pa.min_x, pb.min_x), std::max(pa.max_x, pb.max_x), std::min(pa.min_y, pb.min_y),
         std::max(pa.max_y, pb.max_y)};
    // Any mix of reverted and unreverted ends may be live when the pair is
    // tested, so a link "may be" vertical or horizontal if any mix is.
    const double ax0 = links.x[s.a], ax1 = links.old_x[s.a], bx0 = links.x[s.b], bx1 = links.old_x[s.b];
    const double ay0 = links.y[s.a], ay1 = links.old_y[s.a], by0 = links.y[s.b], by1 = links.old_y[s.b];
    const bool maybe_vertical = ax0 == bx0 || ax0 == bx1 || ax1 == bx0 || ax1 == bx1;
    const bool maybe_horizontal = ay0 == by0 || ay0 == by1 || ay1 == by0 || ay1 == by1;
    if (maybe_vertical || maybe_horizontal) {
      special_[i] = 1;
      specials_.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    const bool y_overlap = b.min_y <= e.max_y && b.max_y >= e.min_y;
    in_grid_[i] = y_overlap && b.max_x >= e.min_x && (side != mass_side::left || b.min_x <= e.max_x);
  }
  grid_.build(boxes_, in_grid_);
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
  // General links can only pass where their box shares the mass's rows: next
  // to the mass (left masses), or anywhere right of it (right masses: the
  // 2008 parity ray points to +x).
  if (side_ == mass_side::left)
    grid_.query({mx0, mx1, my0, my1}, out_);
  else
    grid_.query_right_of(mx0, my0, my1, out_);
  out_.insert(out_.end(), specials_.begin(), specials_.end());
  std::size_t kept = 0;
  for (const std::uint32_t i : out_)
    if (passes(i, mx0, mx1, my0, my1)) out_[kept++] = i;
  out_.resize(kept);
  std::sort(out_.begin(), out_.end());
  return out_;
}

std::span<const std::uint32_t> broad_phase::swept_candidates(std::size_t m) {
  const aabb& path = masses_->box[m];
  out_.clear();
  grid_.query(path, out_);
  out_.insert(out_.end(), specials_.begin(), specials_.end());
  std::size_t kept = 0;
  for (const std::uint32_t i : out_) {
    const aabb& b = boxes_[i];
    if (b.max_x >= path.min_x && b.min_x <= path.max_x && b.max_y >= path.min_y && b.min_y <= path.max_y)
      out_[kept++] = i;
  }
  out_.resize(kept);
  return out_;
}

}  // namespace soda::classic
