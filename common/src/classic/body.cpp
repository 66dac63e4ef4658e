#include "soda/classic/body.hpp"

#include <cmath>
#include <numbers>

namespace soda::classic {

namespace {

box file_box(const model& m) {
  box b;
  for (const auto& p : m.masses) b.grow(p.x, p.y);
  return b;
}

link to_link(const spring& s) { return {s.a, s.b, s.rest_length, 0.0, 0.0}; }
link to_link(const muscle& s) {
  const double p = s.phase * 2.0 * std::numbers::pi;
  return {s.a, s.b, s.rest_length, std::abs(s.amplitude), s.phase, std::sin(p), std::cos(p)};
}

}  // namespace

double left_shift(const model& m, double arena_width) {
  return arena_width / 2.0 - file_box(m).right - 10.0;
}

double right_shift(const model& m, double arena_width) {
  return arena_width / 2.0 - file_box(m).left + 10.0;
}

body make_body(const model& m, double shift) {
  body b;
  const std::size_t n = m.masses.size();
  for (auto* v : {&b.x, &b.y, &b.vx, &b.vy, &b.old_x, &b.old_y, &b.old_vx, &b.old_vy, &b.ax, &b.ay})
    v->assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = m.masses[i];
    b.set_vx(i, p.vx);
    b.set_vy(i, p.vy);
    b.set_x(i, p.x);
    b.set_y(i, p.y);
    b.set_x(i, b.x[i] + shift);
  }
  b.bounds = file_box(m);
  for (const auto& s : m.springs) b.springs.push_back(to_link(s));
  for (const auto& s : m.muscles) b.muscles.push_back(to_link(s));
  b.friction = m.friction;
  b.gravity = m.gravity;
  b.k = m.springyness;
  b.wave_amplitude = m.wave_.amplitude;
  b.wave_phase = m.wave_.phase;
  b.wave_speed = m.wave_.speed;
  return b;
}

}  // namespace soda::classic
