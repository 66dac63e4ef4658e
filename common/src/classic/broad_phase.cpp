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

  for (std::size_t i = 0; i < n; ++i) {
    const link& s = i < n_springs ? links.springs[i] : links.muscles[i - n_springs];
    const double ax[2] = {links.x[s.a], links.old_x[s.a]}, bx[2] = {links.x[s.b], links.old_x[s.b]};
    const double ay[2] = {links.y[s.a], links.old_y[s.a]}, by[2] = {links.y[s.b], links.old_y[s.b]};
    link_box& b = boxes_[i];
    b.min_x = std::min({ax[0], ax[1], bx[0], bx[1]});
    b.max_x = std::max({ax[0], ax[1], bx[0], bx[1]});
    b.min_y = std::min({ay[0], ay[1], by[0], by[1]});
    b.max_y = std::max({ay[0], ay[1], by[0], by[1]});
    // Any mix of reverted and unreverted ends may be live when the pair is tested.
    b.maybe_vertical = ax[0] == bx[0] || ax[0] == bx[1] || ax[1] == bx[0] || ax[1] == bx[1];
    b.maybe_horizontal = ay[0] == by[0] || ay[0] == by[1] || ay[1] == by[0] || ay[1] == by[1];
  }

  // The order persists between frames and changes little, so insertion sort is
  // close to linear here.
  if (order_.size() != n) {
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<std::uint32_t>(i);
  }
  const bool left = side == mass_side::left;
  auto before = [&](std::uint32_t p, std::uint32_t q) {
    return left ? boxes_[p].min_x < boxes_[q].min_x : boxes_[p].max_x > boxes_[q].max_x;
  };
  for (std::size_t i = 1; i < n; ++i) {
    const std::uint32_t v = order_[i];
    std::size_t j = i;
    while (j > 0 && before(v, order_[j - 1])) {
      order_[j] = order_[j - 1];
      --j;
    }
    order_[j] = v;
  }
}

std::span<const std::uint32_t> broad_phase::candidates(const body& masses, std::size_t m) {
  const double mx0 = std::min(masses.x[m], masses.old_x[m]);
  const double mx1 = std::max(masses.x[m], masses.old_x[m]);
  const double my0 = std::min(masses.y[m], masses.old_y[m]);
  const double my1 = std::max(masses.y[m], masses.old_y[m]);
  out_.clear();
  if (side_ == mass_side::left) {
    // Every case needs the mass at or right of the link's left end.
    for (const std::uint32_t i : order_) {
      const link_box& b = boxes_[i];
      if (b.min_x > mx1) break;
      const bool y_overlap = my0 <= b.max_y && my1 >= b.min_y;
      const bool general = y_overlap && mx0 <= b.max_x;
      const bool horizontal = b.maybe_horizontal && my0 <= b.max_y;
      const bool vertical = b.maybe_vertical && mx0 <= b.max_x + speed_limit;
      if (general || horizontal || vertical) out_.push_back(i);
    }
  } else {
    // Every case needs the mass at or left of the link's right end.
    for (const std::uint32_t i : order_) {
      const link_box& b = boxes_[i];
      if (b.max_x < mx0) break;
      const bool y_overlap = my0 <= b.max_y && my1 >= b.min_y;
      const bool horizontal = b.maybe_horizontal && my0 <= b.max_y;
      const bool vertical = b.maybe_vertical && mx1 >= b.min_x - speed_limit;
      if (y_overlap || horizontal || vertical) out_.push_back(i);
    }
  }
  std::sort(out_.begin(), out_.end());
  return out_;
}

}  // namespace soda::classic
