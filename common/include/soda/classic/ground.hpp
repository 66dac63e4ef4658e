// The ground is the line y = 0. A mass that would end at or below it is put on
// it; a downward velocity is reflected with factor 0.75 and the horizontal
// velocity keeps a tenth (the position already moved with the full vx).
#pragma once

namespace soda::classic {

inline constexpr double ground_height = 0.0;
inline constexpr double surface_friction = 0.1;
inline constexpr double surface_reflection = -0.75;

inline void apply_ground(double& px, double& py, double& vx, double& vy) {
  (void)px;
  if (py <= ground_height) {
    if (vy < 0) vy = vy * surface_reflection;
    py = ground_height;
    vx *= surface_friction;
  }
}

}  // namespace soda::classic
