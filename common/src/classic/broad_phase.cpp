#include "soda/classic/broad_phase.hpp"

#include <algorithm>
#include <cmath>

namespace soda::classic {

namespace {

constexpr double safe_range = 9000.0;

bool in_range(double v) { return v >= -safe_range && v <= safe_range; }  // false for NaN

}  // namespace

void broad_phase::prepare(mass_side side, const body& masses, const body& links) {
  side_ = side;
  const std::size_t n_springs = links.springs.size();
  const std::size_t n = n_springs + links.muscles.size();
  boxes_.resize(n);
  usable_ = true;
  for (std::size_t i = 0; i < masses.size() && usable_; ++i)
    usable_ = in_range(masses.x[i]) && in_range(masses.y[i]) && in_range(masses.old_x[i]) &&
              in_range(masses.old_y[i]);
  for (std::size_t i = 0; i < links.size() && usable_; ++i)
    usable_ = in_range(links.x[i]) && in_range(links.y[i]) && in_range(links.old_x[i]) &&
              in_range(links.old_y[i]);
  if (!usable_) return;

  special_.assign(n, 0);
  specials_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const link& s = i < n_springs ? links.springs[i] : links.muscles[i - n_springs];
    const double ax[2] = {links.x[s.a], links.old_x[s.a]}, bx[2] = {links.x[s.b], links.old_x[s.b]};
    const double ay[2] = {links.y[s.a], links.old_y[s.a]}, by[2] = {links.y[s.b], links.old_y[s.b]};
    aabb& b = boxes_[i];
    b.min_x = std::min({ax[0], ax[1], bx[0], bx[1]});
    b.max_x = std::max({ax[0], ax[1], bx[0], bx[1]});
    b.min_y = std::min({ay[0], ay[1], by[0], by[1]});
    b.max_y = std::max({ay[0], ay[1], by[0], by[1]});
    // Any mix of reverted and unreverted ends may be live when the pair is
    // tested, so a link "may be" vertical or horizontal if any mix is.
    const bool maybe_vertical = ax[0] == bx[0] || ax[0] == bx[1] || ax[1] == bx[0] || ax[1] == bx[1];
    const bool maybe_horizontal = ay[0] == by[0] || ay[0] == by[1] || ay[1] == by[0] || ay[1] == by[1];
    if (maybe_vertical || maybe_horizontal) {
      special_[i] = 1;
      specials_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  // Only links that some mass of the other model could pass go into the grid:
  // those near the masses' extent (and, for right masses, anywhere right of
  // its left edge, for the parity ray). Usually a small part of the model.
  double ex0 = masses.x[0], ex1 = masses.x[0], ey0 = masses.y[0], ey1 = masses.y[0];
  for (std::size_t i = 0; i < masses.size(); ++i) {
    ex0 = std::min({ex0, masses.x[i], masses.old_x[i]});
    ex1 = std::max({ex1, masses.x[i], masses.old_x[i]});
    ey0 = std::min({ey0, masses.y[i], masses.old_y[i]});
    ey1 = std::max({ey1, masses.y[i], masses.old_y[i]});
  }
  in_grid_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (special_[i]) continue;
    const aabb& b = boxes_[i];
    const bool y_overlap = b.min_y <= ey1 && b.max_y >= ey0;
    in_grid_[i] = y_overlap && b.max_x >= ex0 && (side != mass_side::left || b.min_x <= ex1);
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

std::span<const std::uint32_t> broad_phase::candidates(const body& masses, std::size_t m) {
  const double mx0 = std::min(masses.x[m], masses.old_x[m]);
  const double mx1 = std::max(masses.x[m], masses.old_x[m]);
  const double my0 = std::min(masses.y[m], masses.old_y[m]);
  const double my1 = std::max(masses.y[m], masses.old_y[m]);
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

std::span<const std::uint32_t> broad_phase::swept_candidates(const body& masses, std::size_t m) {
  const aabb path{std::min(masses.x[m], masses.old_x[m]), std::max(masses.x[m], masses.old_x[m]),
                  std::min(masses.y[m], masses.old_y[m]), std::max(masses.y[m], masses.old_y[m])};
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
