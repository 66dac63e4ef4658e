// The Hooke forces of one model's springs and muscles in one frame: the same
// numbers as apply_spring_force (spring_force.hpp) and muscle_length
// (muscle_length.hpp) link by link, summed per mass in the same order, so
// bit for bit the same accelerations, but computed eight links at a time
// where the CPU has AVX-512F (chosen at run time) and two at a time with SSE2
// otherwise (lanes doing the same IEEE operations; no FMA).
// Positions do not change while forces are summed, so a link's force never
// depends on an earlier link's; only the sums do, and each mass's x and y
// sums still see the links in order.
//
// A link that exerts nothing (at rest, or both ends at one point) adds +0.0
// to its ends here instead of being skipped. That leaves every sum as it was:
// the sums start at +0.0 and a sum that is +0.0 or not zero stays so (only
// -0.0 + -0.0 gives -0.0 under round-to-nearest), so adding +0.0 never
// changes a bit.
//
// Threading: one instance per simulation and model; not shared.
#pragma once

#include <cstdint>
#include <vector>

#include "soda/classic/body.hpp"

namespace soda::classic {

class link_forces {
 public:
  // Copies the links of `b`, which every later call must be given.
  explicit link_forces(const body& b);
  link_forces() = default;

  // b.ax, b.ay = the frame's spring and muscle forces, summed springs first
  // (the 2008 left model) or muscles first (the right one).
  void apply(body& b, bool springs_first);

 private:
  struct link_set {
    std::vector<std::uint32_t> a, b;
    std::vector<double> rest;
  };
  void add(double k, const link_set& s, const double* rest);

  link_set springs_, muscles_;
  std::vector<double> muscle_amplitude_, muscle_sin_phase_, muscle_cos_phase_;
  std::vector<double> muscle_rest_;  // of this frame
  std::vector<double> xy_, axy_;     // positions and sums, x and y of each mass side by side
  bool wide_ = false;                // eight links per step (link_forces_wide.hpp)
};

}  // namespace soda::classic
