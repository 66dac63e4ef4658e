#include "soda/box_grid.hpp"

#include <algorithm>
#include <cmath>

namespace soda {

// Callers pass coordinates clamped into the grid's extent, where the
// truncation below is a floor.
inline int box_grid::column(double x) const {
  const double c = (std::clamp(x, x0_, x1_) - x0_) * inv_cell_;
  return std::min(static_cast<int>(c), cols_ - 1);
}

inline int box_grid::row(double y) const {
  const double r = (std::clamp(y, y0_, y1_) - y0_) * inv_cell_;
  return std::min(static_cast<int>(r), rows_ - 1);
}

void box_grid::build(const std::vector<aabb>& boxes, const std::vector<char>& include, double min_cell) {
  count_ = 0;
  const auto used = [&](std::size_t i) { return include.empty() || include[i]; };
  double size_sum = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!used(i)) continue;
    const aabb& b = boxes[i];
    if (count_ == 0) {
      x0_ = b.min_x, x1_ = b.max_x, y0_ = b.min_y, y1_ = b.max_y;
    } else {
      x0_ = std::min(x0_, b.min_x), x1_ = std::max(x1_, b.max_x);
      y0_ = std::min(y0_, b.min_y), y1_ = std::max(y1_, b.max_y);
    }
    size_sum += std::max(b.max_x - b.min_x, b.max_y - b.min_y);
    ++count_;
  }
  if (stamp_.size() != boxes.size()) stamp_.assign(boxes.size(), query_id_);
  if (count_ == 0) {
    cols_ = rows_ = 0;
    return;
  }
  // Cells about as large as the boxes themselves: a box then covers a few
  // cells, and a small query a few cells of a few boxes each.
  const double mean_size = size_sum / static_cast<double>(count_);
  cell_ = std::max({min_cell, mean_size, (x1_ - x0_) / max_cells, (y1_ - y0_) / max_cells});
  inv_cell_ = 1.0 / cell_;
  cols_ = std::min(max_cells, 1 + static_cast<int>((x1_ - x0_) * inv_cell_));
  rows_ = std::min(max_cells, 1 + static_cast<int>((y1_ - y0_) * inv_cell_));
  start_.assign(static_cast<std::size_t>(cols_ * rows_) + 1, 0);
  ranges_.resize(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!used(i)) continue;
    const aabb& b = boxes[i];
    cell_range& c = ranges_[i];
    c = {column(b.min_x), column(b.max_x), row(b.min_y), row(b.max_y)};
    for (int r = c.r0; r <= c.r1; ++r)
      for (int k = c.c0; k <= c.c1; ++k) ++start_[static_cast<std::size_t>(r * cols_ + k) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!used(i)) continue;
    const cell_range& c = ranges_[i];
    for (int r = c.r0; r <= c.r1; ++r)
      for (int k = c.c0; k <= c.c1; ++k) items_[fill_[static_cast<std::size_t>(r * cols_ + k)]++] = static_cast<std::uint32_t>(i);
  }
}

void box_grid::collect(int c0, int c1, int r0, int r1, std::vector<std::uint32_t>& out) {
  ++query_id_;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const std::size_t cell = static_cast<std::size_t>(r * cols_ + c);
      for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) {
        const std::uint32_t i = items_[k];
        if (stamp_[i] == query_id_) continue;
        stamp_[i] = query_id_;
        out.push_back(i);
      }
    }
  }
}

void box_grid::query(const aabb& region, std::vector<std::uint32_t>& out) {
  if (count_ == 0) return;
  if (region.max_x < x0_ || region.min_x > x1_ || region.max_y < y0_ || region.min_y > y1_) return;
  collect(column(region.min_x), column(region.max_x), row(region.min_y), row(region.max_y), out);
}

void box_grid::query_right_of(double min_x, double min_y, double max_y, std::vector<std::uint32_t>& out) {
  if (count_ == 0) return;
  if (min_x > x1_ || max_y < y0_ || min_y > y1_) return;
  collect(column(min_x), cols_ - 1, row(min_y), row(max_y), out);
}

}  // namespace soda
