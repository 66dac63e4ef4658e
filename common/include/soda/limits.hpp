// Limits on what a model may contain. They bound the cost of a bout (forces are
// O(masses + springs) per frame, contact tests at worst O(masses x springs)) and
// keep every number in the range where the 2008 rules are meaningful (its
// bounding-box sentinels sit at +-10000). Documented in docs/models.md.
#pragma once

#include <cstddef>

namespace soda {

struct model_limits {
  std::size_t max_file_bytes = 1 << 20;  // 1 MiB; car.xml, the largest real model, is 211 KiB
  std::size_t max_masses = 400;
  std::size_t max_links = 1200;  // springs + muscles
  std::size_t max_nodes = 400;
  double max_abs_coordinate = 5000;    // |x|, |y| of masses and nodes
  double max_abs_velocity = 100;       // |vx|, |vy| (wheel.xml starts at 12.6)
  double max_rest_length = 10000;
  double max_abs_gravity = 10;
  double max_springyness = 10;         // k in [0, 10]
  double max_abs_amplitude = 10;       // wave and muscle amplitude
  double max_abs_phase = 1e6;          // cycles
  double max_abs_wave_speed = 1;       // cycles per frame
};

inline constexpr model_limits default_limits{};

}  // namespace soda
