// The Hooke forces of one model's springs and muscles in one frame: the same
// numbers as apply_spring_force (spring_force.hpp) and muscle_length
// (muscle_length.hpp) link by link, summed per mass in the same order, so
// bit for bit the same accelerations, but computed eight links at a time
// where the CPU has AVX-512F (chosen at run time), four with AVX2, and two at
// a time with SSE2 otherwise (lanes doing the same IEEE operations; no FMA).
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

// Where each link's pull goes, so that each mass's sum reads its entries in
// the 2008 order from consecutive memory (link_forces.cpp). Masses are grouped
// in runs of equal link counts and taken two at a time: a pair's entry j is
// (fx, fy) of the first mass's j-th link next to the second mass's, so one
// 256-bit add advances both sums by one link, each lane in its own order. A
// run of an odd number of masses ends in a pair whose second lane is never
// written (it stays +0.0 and is not stored).
struct link_forces_sum_order {
  struct run {
    std::uint32_t count, pairs;  // links per mass, pairs in the run
  };
  std::vector<run> runs;
  std::vector<std::uint32_t> mass;  // two per pair, in run order; no_mass for an empty lane
  // Per link (springs then muscles, then the padding links_ ends with): the
  // offset in doubles of (fx, fy) in the slots for its a end, and of (-fx,
  // -fy) for its b end. A padding link's go to two doubles no sum reads.
  std::vector<std::uint32_t> slot_a, slot_b;
  // Per slot (two doubles): for a b end's, the offset of its link's a end
  // slot, which holds (fx, fy) itself; no_mass for an a end's or an unused one.
  std::vector<std::uint32_t> a_end_of;
  static constexpr std::uint32_t no_mass = 0xffffffffu;
};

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
  using sum_order = link_forces_sum_order;
  void add(double k, const link_set& s, const double* rest);
  void pulls(double k, const sum_order& order, double* slots, bool exact) const;
  bool sum(body& b, const sum_order& order, const double* slots) const;
  void sum_exactly(body& b, const sum_order& order, const double* slots) const;

  link_set springs_, muscles_;  // for add()
  // Springs then muscles, padded with links from mass 0 to itself to a
  // multiple of four: twice the ends' indices (where their (x, y) is in xy_),
  // and the rest lengths, the muscles' of this frame.
  struct {
    std::vector<std::uint32_t> xa, xb;
    std::vector<double> rest;
    std::size_t count = 0;  // without the padding
  } links_;
  std::vector<double> muscle_amplitude_, muscle_sin_phase_, muscle_cos_phase_;
  std::vector<double> xy_, axy_;     // positions and sums, x and y of each mass side by side
  bool wide_ = false;                // eight links per step (link_forces_wide.hpp)
  std::vector<double> slots_[2];     // the pulls, laid out by sums_[springs_first]
  sum_order sums_[2];                // [springs_first]
  bool avx2_ = false;                // four links per step (link_forces_wide.hpp)
};

}  // namespace soda::classic
