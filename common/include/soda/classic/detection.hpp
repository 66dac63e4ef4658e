// The 2008 narrow-phase test of one mass M against one spring or muscle S of
// the other model. M's position (mx, my) is the one captured when M's loop
// began; S's ends are read live, so they may already have been reverted by an
// earlier hit in the same pass.
//
// In order: the x-prune (a left mass entirely left of S, or a right mass
// entirely right of it, cannot hit); then one of three cases by the shape of
// S's current segment:
// - general: M's path crosses S's new or old segment, or M changed side of S's
//   line and a ray from M to x = 10000 crosses exactly one of the segments;
// - vertical (x1 == x2) and horizontal (y1 == y2): distance windows of 10
//   (the speed limit) with the 2008 engine's own asymmetric inequalities.
#pragma once

#include "soda/classic/body.hpp"
#include "soda/classic/geometry.hpp"
#include "soda/classic/speed_limit.hpp"

namespace soda::classic {

enum class hit_case : unsigned char { none, general, vertical, horizontal };

struct hit {
  hit_case kind = hit_case::none;
  double old_slope = 0;  // general case: slope of S's old segment
  int old_side = 0;      // general case: side of M's old position against it
};

enum class mass_side { left, right };

// The far end of the parity ray.
inline constexpr double ray_end_x = 10000.0;

// kind == none when there is no hit.
template <mass_side Side>
inline hit test_pair(double mx, double my, const body& masses, std::size_t m, const body& links,
                     const link& s, bool is_muscle) {
  constexpr bool left = Side == mass_side::left;
  const double x1 = links.x[s.a], x2 = links.x[s.b];
  const double y1 = links.y[s.a], y2 = links.y[s.b];
  if (left ? (mx < x1 && mx < x2) : (mx > x1 && mx > x2)) return {};

  if (x1 != x2 && y1 != y2) {
    const double new_slope = (y1 - y2) / (x1 - x2);
    const double mox = masses.old_x[m], moy = masses.old_y[m];
    const int new_side = side_of_line(mx, my, y1 - new_slope * x1, new_slope);
    const double o1x = links.old_x[s.a], o2x = links.old_x[s.b];
    const double o1y = links.old_y[s.a], o2y = links.old_y[s.b];
    const double old_slope = (o1y - o2y) / (o1x - o2x);
    const int old_side = side_of_line(mox, moy, o1y - old_slope * o1x, old_slope);
    const bool crossed = segments_intersect(x1, y1, x2, y2, mx, my, mox, moy) ||
                         segments_intersect(o1x, o1y, o2x, o2y, mx, my, mox, moy);
    bool hit_now = crossed;
    if (!hit_now && (left ? (old_side == 1 && new_side == -1) : (old_side == -1 && new_side == 1))) {
      const int rays = int(segments_intersect(mx, my, ray_end_x, my, x1, y1, x2, y2)) +
                       int(segments_intersect(mx, my, ray_end_x, my, o1x, o1y, o2x, o2y));
      hit_now = rays == 1;
    }
    if (!hit_now) return {};
    return {hit_case::general, old_slope, old_side};
  }
  if (x1 == x2) {
    if (left) {
      if (mx < x1) return {};
      if (is_muscle ? mx <= x1 + speed_limit : mx < x1 + speed_limit) return {hit_case::vertical};
      return {};
    }
    if (mx > x1) return {};
    if (mx > x1 - speed_limit) return {hit_case::vertical};
    return {};
  }
  // y1 == y2, x1 != x2
  if (my > y1) return {};
  bool inside;
  if (left)
    inside = is_muscle ? my <= y1 - speed_limit : my < y1 + speed_limit;
  else
    inside = my < y1 - speed_limit;
  if (inside) return {hit_case::horizontal};
  return {};
}

}  // namespace soda::classic
