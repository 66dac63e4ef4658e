// Candidate pairs for the classic narrow phase, so a frame after contact costs
// about (masses near the contact zone) x (links near it) instead of every
// mass x every link.
//
// Exactness: the classic pass reverts positions while it runs, but every
// coordinate it can read stays one of {current, old} per axis. Each link's box
// therefore covers both ends at both times, and each mass's box its two
// positions. A pair is dropped only when no hit case of the 2008 test can fire
// for any position in those boxes (derivation in docs/classic-broad-phase.md).
// Candidates come out in the all-pairs loop's order (springs, then muscles, by
// index), so the narrow phase produces the same events in the same order.
// Frames with a coordinate near the 2008 sentinels (|v| > 9000) or a NaN are
// not filtered at all.
//
// Threading: one instance per simulation; not shared.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "soda/classic/body.hpp"
#include "soda/classic/detection.hpp"

namespace soda::classic {

class broad_phase {
 public:
  // Boxes every link of `links` for this pass. `masses` is the other model.
  void prepare(mass_side side, const body& masses, const body& links);

  // False when this frame must be tested on all pairs.
  bool usable() const { return usable_; }

  // Link indices to test for mass m (springs 0..S-1, then muscles S..), in order.
  std::span<const std::uint32_t> candidates(const body& masses, std::size_t m);

 private:
  struct link_box {
    double min_x, max_x, min_y, max_y;
    bool maybe_vertical, maybe_horizontal;
  };
  mass_side side_ = mass_side::left;
  bool usable_ = false;
  std::vector<link_box> boxes_;
  std::vector<std::uint32_t> order_;  // by min_x ascending (left masses) or max_x descending
  std::vector<std::uint32_t> out_;
};

}  // namespace soda::classic
