// The 2008 collision response, applied at once, so later pairs of the same pass
// see its reverts. The positions involved go back to their old copies (general
// case both axes, vertical x only, horizontal y only); the three masses share
// out 95% of their previous-frame "energy" per axis, sqrt((a^2 + b^2 + m^2)/3 * 0.95),
// with signs that push the mass and the spring apart.
#pragma once

#include <cmath>

#include "soda/classic/body.hpp"
#include "soda/classic/detection.hpp"

namespace soda::classic {

inline constexpr double energy_left = 0.95;

inline double shared_speed(double a, double b, double m) {
  return std::sqrt((a * a + b * b + m * m) / 3.0 * energy_left);
}

template <mass_side Side>
inline void respond(const hit& h, body& masses, std::size_t m, body& links, const link& s) {
  constexpr bool left = Side == mass_side::left;
  const std::size_t a = s.a, b = s.b;
  switch (h.kind) {
    case hit_case::none:
      return;
    case hit_case::general: {
      masses.revert_x(m);
      masses.revert_y(m);
      links.revert_x(a);
      links.revert_x(b);
      links.revert_y(a);
      links.revert_y(b);
      const double kx = shared_speed(links.old_vx[a], links.old_vx[b], masses.old_vx[m]);
      const double ky = shared_speed(links.old_vy[a], links.old_vy[b], masses.old_vy[m]);
      masses.set_vx(m, left ? 0.0 - kx : kx);
      links.set_vx(a, left ? kx : 0.0 - kx);
      links.set_vx(b, left ? kx : 0.0 - kx);
      // The mass goes up (and the spring down) when it came from above the
      // spring's old line; "above" is spelled through the 2008 side convention.
      const bool mass_up = left ? ((h.old_slope > 0) == (h.old_side == 1))
                                : ((h.old_slope > 0) != (h.old_side == -1));
      masses.set_vy(m, mass_up ? ky : 0.0 - ky);
      links.set_vy(a, mass_up ? 0.0 - ky : ky);
      links.set_vy(b, mass_up ? 0.0 - ky : ky);
      return;
    }
    case hit_case::vertical: {
      masses.revert_x(m);
      links.revert_x(a);
      links.revert_x(b);
      const double kx = shared_speed(links.old_vx[a], links.old_vx[b], masses.old_vx[m]);
      masses.set_vx(m, left ? 0.0 - kx : kx);
      links.set_vx(a, left ? kx : 0.0 - kx);
      links.set_vx(b, left ? kx : 0.0 - kx);
      return;
    }
    case hit_case::horizontal: {
      masses.revert_y(m);
      links.revert_y(a);
      links.revert_y(b);
      const double ky = shared_speed(links.old_vy[a], links.old_vy[b], masses.old_vy[m]);
      masses.set_vy(m, ky);
      links.set_vy(a, 0.0 - ky);
      links.set_vy(b, 0.0 - ky);
      return;
    }
  }
}

}  // namespace soda::classic
