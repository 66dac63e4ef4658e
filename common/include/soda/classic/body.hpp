// One model's state under the classic (2008) rules, structure-of-arrays.
//
// The 2008 engine stores, per mass, the value before the latest setter call
// next to each of x, y, vx, vy ("old"). A revert sets a value back to its old
// copy without touching the copy; a setter moves the current value into the
// copy. Collision tests and responses read those copies, so they are kept here
// with exactly those semantics (set_* and revert_*), and every write to the
// state goes through them.
#pragma once

#include <vector>

#include "soda/model.hpp"

namespace soda::classic {

struct link {
  int a = 0, b = 0;  // mass indices
  double rest_length = 0;
  double amplitude = 0;  // |muscle amplitude| (the 2008 engine takes abs); 0 for springs
  double phase = 0;      // cycles
  double sin_phase = 0, cos_phase = 1;  // of 2 pi phase (muscle_length.hpp)
};

// The 2008 bounding box starts at these sentinels, not at infinities.
inline constexpr double bound_sentinel = 10000.0;

struct box {
  double left = bound_sentinel, right = -bound_sentinel;
  double bottom = bound_sentinel, top = -bound_sentinel;
  void reset() { *this = box{}; }
  void grow(double x, double y) {
    if (x < left) left = x;
    if (x > right) right = x;
    if (y > top) top = y;
    if (y < bottom) bottom = y;
  }
};

struct body {
  std::vector<double> x, y, vx, vy;
  std::vector<double> old_x, old_y, old_vx, old_vy;
  std::vector<double> ax, ay;  // accumulated spring forces of the frame (mass = 1)
  std::vector<link> springs, muscles;
  double friction = 0, gravity = 0, k = 0;
  double wave_amplitude = 0, wave_phase = 0, wave_speed = 0;
  double counter = 0;  // the muscle clock n; +-1 per frame
  bool flipped = false;
  box bounds;

  std::size_t size() const { return x.size(); }

  void set_x(std::size_t i, double v) { old_x[i] = x[i]; x[i] = v; }
  void set_y(std::size_t i, double v) { old_y[i] = y[i]; y[i] = v; }
  void set_vx(std::size_t i, double v) { old_vx[i] = vx[i]; vx[i] = v; }
  void set_vy(std::size_t i, double v) { old_vy[i] = vy[i]; vy[i] = v; }
  void revert_x(std::size_t i) { x[i] = old_x[i]; }
  void revert_y(std::size_t i) { y[i] = old_y[i]; }
};

// Builds the state as the 2008 loader leaves it: positions and velocities from
// the file (their old copies zero), translated in x by `shift` with a setter,
// bounding box grown over the file's positions.
body make_body(const model& m, double shift);

// The 2008 placement: the x shift that puts a left model's right edge at
// width/2 - 10, or a right model's left edge at width/2 + 10.
double left_shift(const model& m, double arena_width);
double right_shift(const model& m, double arena_width);

}  // namespace soda::classic
