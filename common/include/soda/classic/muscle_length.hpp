// Rest length of a muscle at muscle-clock n (classic rules):
//   L(n) = L0 * (1 + (A*|a|) * sin((((s*n) + phase) - wave_phase) * 2 * pi))
// evaluated in exactly that order.
#pragma once

#include <cmath>
#include <numbers>

#include "soda/classic/body.hpp"

namespace soda::classic {

inline double muscle_length(const body& b, const link& m) {
  const double angle = (((b.wave_speed * b.counter) + m.phase) - b.wave_phase) * 2.0 * std::numbers::pi;
  return m.rest_length * (1.0 + b.wave_amplitude * m.amplitude * std::sin(angle));
}

}  // namespace soda::classic
