// Continuous detection of a moving point passing through a moving segment
// during one frame: positions move linearly from their start (0) to their end
// (1) of frame. Used by the arena rules to find contacts and by both rule sets
// to count tunnelling.
//
// A crossing is a strict change of side of the segment's line, from the start
// to the end of the frame, at a moment when the point lies within the segment
// (the side function is quadratic in time, so a change of sign has exactly one
// root in the frame, found by bisection from interpolated positions).
//
// Mirror exactness: every expression is odd or even in x, so mirroring all
// inputs (x -> -x) gives the same t and s and the opposite sides, bit for bit.
#pragma once

#include <optional>

namespace soda {

struct point {
  double x = 0, y = 0;
};

struct moving_point {
  point from, to;
  point at(double t) const { return {from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)}; }
};

// The sign of the cross product (b - a) x (p - a): +1 left of a->b, -1 right, 0 on the line.
inline int side_of(point p, point a, point b) {
  const double c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  return (c > 0) - (c < 0);
}

struct crossing {
  double t;  // when, as a fraction of the frame
  double s;  // where along the segment, 0 at a, 1 at b
  int side_before;  // side_of at the start of the frame (+1 or -1)
};

// When and where, given that p changed sides (before == -after != 0).
std::optional<crossing> locate_crossing(const moving_point& p, const moving_point& a, const moving_point& b,
                                        int before);

// Most candidate pairs never change sides: that test is inline.
inline std::optional<crossing> find_crossing(const moving_point& p, const moving_point& a,
                                             const moving_point& b) {
  const int before = side_of(p.from, a.from, b.from);
  if (before == 0) return std::nullopt;
  const int after = side_of(p.to, a.to, b.to);
  if (before != -after) return std::nullopt;
  return locate_crossing(p, a, b, before);
}

}  // namespace soda
