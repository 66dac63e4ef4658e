// Rest length of a muscle at muscle-clock n (classic rules):
//   L(n) = L0 * (1 + (A*|a|) * sin(2 pi ((s*n + phase) - wave_phase)))
//
// The sine is evaluated as sin(w + p) = sin w cos p + cos w sin p, with the
// model's wave angle w = 2 pi (s*n - wave_phase) computed once per frame and the
// muscle's own angle p = 2 pi phase once per bout, instead of one sin per muscle
// per frame. Both forms carry an argument error of about one ulp of the angle;
// the 2008 engine's Java sin differs from glibc's by as much (physics doc 10).
#pragma once

#include <cmath>
#include <numbers>

#include "soda/classic/body.hpp"

namespace soda::classic {

struct wave_angle {
  double sin_w, cos_w;
};

inline wave_angle wave_at(const body& b) {
  const double w = ((b.wave_speed * b.counter) - b.wave_phase) * 2.0 * std::numbers::pi;
  return {std::sin(w), std::cos(w)};
}

inline double muscle_length(const body& b, const link& m, wave_angle w) {
  const double s = w.sin_w * m.cos_phase + w.cos_w * m.sin_phase;
  return m.rest_length * (1.0 + b.wave_amplitude * m.amplitude * s);
}

}  // namespace soda::classic
