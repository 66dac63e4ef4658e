#include "soda/model.hpp"

#include <algorithm>

namespace soda {

bounds model_bounds(const model& m) {
  if (m.masses.empty()) return {0, 0, 0, 0};
  bounds b{m.masses[0].x, m.masses[0].x, m.masses[0].y, m.masses[0].y};
  for (const auto& p : m.masses) {
    b.min_x = std::min(b.min_x, p.x);
    b.max_x = std::max(b.max_x, p.x);
    b.min_y = std::min(b.min_y, p.y);
    b.max_y = std::max(b.max_y, p.y);
  }
  return b;
}

}  // namespace soda
