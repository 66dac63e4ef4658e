// The two geometric predicates of the 2008 collision test, with its exact
// arithmetic (the subtraction order decides the last bit, and so the result on
// touching cases):
// - segments_intersect: closed segments; touching and collinear overlap count
//   (java.awt.geom.Line2D semantics);
// - side_of_line: which side of y = slope*x + c a point lies on, with the 2008
//   sign conventions, including what infinities and NaNs make of it.
#pragma once

namespace soda::classic {

inline int relative_ccw(double x1, double y1, double x2, double y2, double px, double py) {
  x2 -= x1;
  y2 -= y1;
  px -= x1;
  py -= y1;
  double ccw = px * y2 - py * x2;
  if (ccw == 0.0) {
    ccw = px * x2 + py * y2;
    if (ccw > 0.0) {
      px -= x2;
      py -= y2;
      ccw = px * x2 + py * y2;
      if (ccw < 0.0) ccw = 0.0;
    }
  }
  return (ccw < 0.0) ? -1 : ((ccw > 0.0) ? 1 : 0);
}

inline bool segments_intersect(double x1, double y1, double x2, double y2, double x3, double y3,
                               double x4, double y4) {
  return relative_ccw(x1, y1, x2, y2, x3, y3) * relative_ccw(x1, y1, x2, y2, x4, y4) <= 0 &&
         relative_ccw(x3, y3, x4, y4, x1, y1) * relative_ccw(x3, y3, x4, y4, x2, y2) <= 0;
}

// +1 or -1 for the two sides, 0 on the line. For slope > 0, -1 is below the
// line; for slope < 0, -1 is above it; a zero or NaN slope always gives +1.
inline int side_of_line(double x, double y, double intercept, double slope) {
  const double r = y - (slope * x) - intercept;
  if (slope > 0) {
    if (r < 0) return -1;
    if (r == 0) return 0;
  } else if (slope < 0) {
    if (r > 0) return -1;
    if (r == 0) return 0;
  }
  return 1;
}

}  // namespace soda::classic
