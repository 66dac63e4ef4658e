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
// masses, whose 2008 parity ray points to +x), so a pair_cache per direction,
// kept across frames, lists every link that can pass and each frame re-tests
// just those. The two caches are always rebuilt together, so they share one
// reference box per mass and one check of it per frame. Links beyond the
// other model's extent (every case needs a left mass at or right of a link's
// left end, a right mass at or left of its right end) are not even boxed.
// Candidates come out in the all-pairs loop's order (springs, then muscles, by
// index), so the narrow phase produces the same events in the same order.
// While it lists a mass's candidates, it also records the links the
// tunnelling count needs (swept box overlap, a subset of either side's
// condition), so that count reads no list twice.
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

// extent.max_x and extent.min_x of mass_boxes::compute(b), bit for bit, for a
// b with masses, without the boxes: most frames only need to know that the
// models are apart.
double extent_max_x(const body& b);
double extent_min_x(const body& b);

// extent_max_x(left) < extent_min_x(right): the models cannot touch or cross
// this frame. Four masses per step with AVX2 where the CPU has it; a NaN
// position (where the fold's order could show) asks the two above.
bool swept_apart(const body& left, const body& right);

class broad_phase {
 public:
  // Boxes the links of both models for this frame's pass, in both directions.
  void prepare(const body& left, const mass_boxes& left_box, const body& right, const mass_boxes& right_box);

  // False when this frame must be tested on all pairs.
  bool usable() const { return usable_; }

  // Link indices of the other model to test for mass m of `Side` (springs
  // 0..S-1, then muscles S..), in order. Called for every mass of a side in
  // turn, it also records that mass's swept candidates.
  template <mass_side Side>
  std::span<const std::uint32_t> candidates(std::size_t m);

  // Links whose swept box (both ends, start and end of frame) meets mass m's
  // path box, for the tunnelling count after the pass (positions only shrink
  // back to their old copies during a pass, so the boxes still cover them).
  // `recorded`: candidates() was called for every mass of the side this frame.
  std::span<const std::uint32_t> swept_candidates(mass_side side, std::size_t m, bool recorded);

 private:
  struct special_link {
    aabb box;
    std::uint32_t index;
    std::uint8_t kind;  // may_be_vertical | may_be_horizontal, as of this frame
  };
  static constexpr std::uint8_t may_be_vertical = 1, may_be_horizontal = 2;
  struct link_ends {
    std::uint32_t a, b;
  };
  struct direction {
    const mass_boxes* masses = nullptr;
    std::vector<link_ends> ends;  // of the other model's links, springs then muscles
    pair_cache cache;  // the other links near each mass
    // Per link: its box, or an empty one (+inf..-inf) for a special link, so
    // the list loop needs no special case.
    std::vector<aabb> list_boxes;
    std::vector<special_link> specials;  // tested for every mass, in index order
    // When every special may only be horizontal, a mass entirely above all of
    // them, or beyond their x range, passes none (nor their swept test).
    bool only_horizontal = true;
    aabb special_extent{};
    std::vector<std::uint32_t> out, out_specials;
    std::vector<std::uint32_t> swept, swept_start;  // recorded per mass, CSR
  };
  template <class Reachable>
  static void box_links(direction& d, const body& links, const mass_boxes& link_box, Reachable reachable);
  template <mass_side Side>
  static bool passes_special(const special_link& s, const aabb& mb);

  bool usable_ = false;
  direction left_masses_, right_masses_;
};

}  // namespace soda::classic
