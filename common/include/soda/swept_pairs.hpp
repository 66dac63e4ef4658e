// Candidate (mass, link) pairs for continuous tests over one frame: a mass
// whose path box (start to end of frame) overlaps the box swept by a link of
// the other model. Conservative: any pair find_crossing can report is listed.
// Pairs come out ordered by mass index, then link index (springs, then
// muscles), whatever the internal sort.
//
// Uses a body's old_x/old_y as start-of-frame and x/y as end-of-frame positions.
// Threading: one instance per simulation.
#pragma once

#include <cstdint>
#include <vector>

#include "soda/box_grid.hpp"
#include "soda/classic/body.hpp"

namespace soda {

struct mass_link_pair {
  std::uint32_t mass, link;  // link: springs first, then muscles
};

class swept_pairs {
 public:
  // Fills `out` with the candidates of `masses` against the links of `links`.
  void find(const classic::body& masses, const classic::body& links, std::vector<mass_link_pair>& out);

  // The same, after positions moved a little since the last find on these
  // bodies: reuses its grid when every link still fits its cells.
  void find_again(const classic::body& masses, const classic::body& links,
                  std::vector<mass_link_pair>& out);

 private:
  bool compute_boxes(const classic::body& masses, const classic::body& links);
  void query_all(const classic::body& masses, std::vector<mass_link_pair>& out);

  double links_min_ = 0, links_max_ = 0;
  bool built_ = false;  // the grid matches the last find's bodies
  static constexpr std::size_t max_overflow = 16;
  std::vector<std::uint32_t> overflow_;  // links outside their grid cells
  std::vector<aabb> link_boxes_;
  box_grid grid_;
  std::vector<std::uint32_t> scratch_;
};

// The end points of link i of `b` (springs first, then muscles).
inline const classic::link& link_at(const classic::body& b, std::size_t i) {
  return i < b.springs.size() ? b.springs[i] : b.muscles[i - b.springs.size()];
}

// How many masses of `masses` passed through a link of `links` during the
// frame and ended it on the far side (start: old_x/old_y, end: x/y).
// find_again() when `again`.
int count_tunnelled(const classic::body& masses, const classic::body& links, swept_pairs& pairs,
                    std::vector<mass_link_pair>& scratch, bool again = false);

}  // namespace soda
