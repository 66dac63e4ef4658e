// Moving one model's masses by a frame (classic rules), in mass order:
//   v += acc; v -= v*f (friction); vy -= g (gravity, not damped);
//   per-axis speed limit; p += v; ground; setters; bounding box.
// The box is reset first and grown with each moved mass.
#pragma once

#include "soda/classic/body.hpp"
#include "soda/classic/ground.hpp"
#include "soda/classic/speed_limit.hpp"

namespace soda::classic {

inline void move_masses(body& b) {
  b.bounds.reset();
  const double f = b.friction, g = b.gravity;
  for (std::size_t i = 0; i < b.size(); ++i) {
    double vx = b.vx[i] + b.ax[i];
    vx = vx - vx * f;
    double vy = b.vy[i] + b.ay[i];
    vy = vy - vy * f;
    vy -= g;
    vy = limit_speed(vy);
    vx = limit_speed(vx);
    double px = b.x[i] + vx;
    double py = b.y[i] + vy;
    apply_ground(px, py, vx, vy);
    b.set_vx(i, vx);
    b.set_vy(i, vy);
    b.set_x(i, px);
    b.set_y(i, py);
    b.bounds.grow(px, py);
  }
}

}  // namespace soda::classic
