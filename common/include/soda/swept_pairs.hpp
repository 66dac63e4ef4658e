// Candidate (mass, link) pairs for continuous tests over one frame: a mass
// whose path box (start to end of frame) overlaps the box swept by a link of
// the other model. Conservative: any pair find_crossing can report is listed.
// Pairs come out ordered by mass index, then link index (springs, then
// muscles).
//
// Uses a body's old_x/old_y as start-of-frame and x/y as end-of-frame positions.
// Each call tests the exact box overlap on the links a pair_cache lists for
// the mass; the cache holds across calls and frames while positions stay near
// its last rebuild, so the many searches of a frame (contacts, then every
// failsafe round) share it.
// Threading: one instance per simulation and direction.
#pragma once

#include <cstdint>
#include <vector>

#include "soda/box_grid.hpp"
#include "soda/classic/body.hpp"
#include "soda/crossing.hpp"
#include "soda/pair_cache.hpp"

namespace soda {

struct mass_link_pair {
  std::uint32_t mass, link;  // link: springs first, then muscles
};

class swept_pairs {
 public:
  // Fills `out` with the candidates of `masses` against the links of `links`.
  // Each instance must always be given the same two bodies, in this order.
  void find(const classic::body& masses, const classic::body& links, std::vector<mass_link_pair>& out);

 private:
  pair_cache cache_;
  std::vector<aabb> link_boxes_;  // current; only listed links' are up to date
};

// The end points of link i of `b` (springs first, then muscles).
inline const classic::link& link_at(const classic::body& b, std::size_t i) {
  return i < b.springs.size() ? b.springs[i] : b.muscles[i - b.springs.size()];
}

// Mass i's straight path over the frame: from old_x/old_y to x/y.
inline moving_point path_of(const classic::body& b, std::size_t i) {
  return {{b.old_x[i], b.old_y[i]}, {b.x[i], b.y[i]}};
}

}  // namespace soda
