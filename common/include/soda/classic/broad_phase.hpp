// Candidate pairs for the classic narrow phase, so a frame after contact costs
// about (masses near the contact zone) x (links near it) instead of every
// mass x every link.
//
// Exactness: the classic pass reverts positions while it runs, but every
// coordinate it can read stays one of {current, old} per axis. Each link's box
// therefore covers both ends at both times, and each mass's box its two
// positions. A pair is dropped only when no hit case of the 2008 test can fire
// for any position in those boxes (derivation in docs/classic-rules.md, "The
// broad phase is exact"). Links that may be vertical or horizontal (rare) are
// tested for every mass; for the others, the conditions are box overlap (left
// masses) or y overlap with the link reaching the mass's left edge (right
// masses, whose 2008 parity ray points to +x), so a pair_cache, kept across
// frames, lists every link that can pass and each frame re-tests just those.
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

#include "soda/box_grid.hpp"
#include "soda/classic/body.hpp"
#include "soda/classic/detection.hpp"
#include "soda/pair_cache.hpp"

namespace soda::classic {

// Per mass, the box of its position now and at the start of the frame (every
// value a pass can read), their union, and whether all of it is in the range
// where filtering is exact. Computed once per frame per model.
struct mass_boxes {
  std::vector<aabb> box;
  aabb extent{};
  bool in_range = false;
  void compute(const body& b);
};

class broad_phase {
 public:
  // Boxes every link of `links` for this pass; `masses` is the other model.
  void prepare(mass_side side, const body& masses, const mass_boxes& mass_box, const body& links,
               const mass_boxes& link_box);

  // False when this frame must be tested on all pairs.
  bool usable() const { return usable_; }

  // Link indices to test for mass m (springs 0..S-1, then muscles S..), in order.
  std::span<const std::uint32_t> candidates(std::size_t m);

  // Links whose swept box (both ends, start and end of frame) meets mass m's
  // path box, for the tunnelling count after the pass (positions only shrink
  // back to their old copies during a pass, so the boxes still cover them).
  std::span<const std::uint32_t> swept_candidates(std::size_t m);

 private:
  bool passes(std::size_t i, double mx0, double mx1, double my0, double my1) const;

  mass_side side_ = mass_side::left;
  bool usable_ = false;
  const mass_boxes* masses_ = nullptr;
  std::vector<aabb> boxes_;
  std::vector<char> special_;  // may be vertical or horizontal: tested for every mass
  std::vector<std::uint32_t> specials_;
  std::vector<std::uint32_t> watched_;  // the only links read: listed or maybe special
  std::vector<std::uint32_t> out_specials_;
  pair_cache cache_;           // the other links near each mass
  std::vector<std::uint32_t> out_;
};

}  // namespace soda::classic
