// The per-axis speed limit: each velocity component is clamped to +-10 units
// per frame, so a mass can still move 10*sqrt(2) diagonally.
#pragma once

namespace soda::classic {

inline constexpr double speed_limit = 10.0;

inline double limit_speed(double v) {
  if (v > speed_limit || v < -speed_limit) return v > 0 ? speed_limit : 0.0 - speed_limit;
  return v;
}

}  // namespace soda::classic
