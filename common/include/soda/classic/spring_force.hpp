// Hooke's law for one spring or muscle (classic rules). With d the current
// length and L the rest length, each end is pulled towards the other with
// |k*(d - L)| when stretched and pushed away when compressed. Nothing happens
// when d == L exactly or when both ends coincide.
//
// The 2008 code builds the direction from atan(|dy|/|dx|) and per-quadrant
// signs; dx * (F/d) and dy * (F/d) are the same numbers up to the last bit and
// cost one division instead of three transcendental calls.
#pragma once

#include <cmath>

#include "soda/classic/body.hpp"

namespace soda::classic {

inline void apply_spring_force(body& b, const link& s, double rest_length) {
  const double x1 = b.x[s.a], y1 = b.y[s.a];
  const double x2 = b.x[s.b], y2 = b.y[s.b];
  const double lx = std::abs(x1 - x2), ly = std::abs(y1 - y2);
  const double length = std::sqrt(lx * lx + ly * ly);
  const double extension = length - rest_length;
  if (extension == 0.0 || length == 0.0) return;
  double force = std::abs(b.k * extension);
  if (extension < 0.0) force = -force;
  const double per_length = force / length;
  const double fx = (x2 - x1) * per_length;
  const double fy = (y2 - y1) * per_length;
  b.ax[s.a] += fx;
  b.ay[s.a] += fy;
  b.ax[s.b] -= fx;
  b.ay[s.b] -= fy;
}

}  // namespace soda::classic
