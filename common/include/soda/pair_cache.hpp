// (mass, link) candidate lists kept across frames ("Verlet lists"), so a
// frame in contact costs a pass over short stored lists instead of a grid
// rebuild and a query per mass.
//
// Invariant: while every coordinate of both bodies (x, old_x, y, old_y) lies
// in its mass's reference box, every current box lies in its inflated
// counterpart: a mass's box (both positions) in its reference box, a link's
// box (both ends at both times) in the union of its ends' reference boxes.
// The lists hold every link whose inflated box meets the mass's inflated box
// (bounded) or reaches its rows at or right of its left edge (unbounded to
// the right, for the 2008 parity ray). Both conditions only get easier as
// boxes grow, so any pair that meets them with current boxes is listed.
// A reference box is a mass's two positions at the last rebuild, grown by
// `slack` on every side; any coordinate outside it (or a NaN) rebuilds.
// Lists are sorted by link index (springs, then muscles). The lists depend on
// the links' end points, so an instance must be given bodies of the same two
// models (in the same roles) on every call.
//
// Threading: one instance per simulation and direction; not shared.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "soda/box_grid.hpp"
#include "soda/classic/body.hpp"

namespace soda {

enum class pair_reach { bounded, unbounded_right };

class pair_cache {
 public:
  // Makes links_of() answer for the current positions of both bodies,
  // rebuilding only when some coordinate left its reference box. True when
  // it rebuilt (listed() changed).
  bool update(const classic::body& masses, const classic::body& links, pair_reach reach);

  // Whether the lists answer for the current positions as they are.
  bool holds(const classic::body& masses, const classic::body& links, pair_reach reach) const;
  // The same, from per-mass boxes of both positions (x, old_x by y, old_y)
  // that hold no NaN: a box inside its reference box means both positions are.
  bool holds(const std::vector<aabb>& mass_boxes, const std::vector<aabb>& link_end_boxes, std::size_t n_links,
             pair_reach reach) const;

  // Rebuilds the lists for the current positions, whether or not they hold.
  void rebuild(const classic::body& masses, const classic::body& links, pair_reach reach);

  // Candidate links of mass m, in index order.
  std::span<const std::uint32_t> links_of(std::size_t m) const {
    return {items_.data() + start_[m], items_.data() + start_[m + 1]};
  }

  // Entries over all lists.
  std::size_t total_listed() const { return items_.size(); }

  // Links in some mass's list, in index order.
  std::span<const std::uint32_t> listed() const { return listed_; }

  // Half the margin: how far a coordinate may drift before a rebuild. The
  // lists are exact for any value; this only trades rebuilds for list length
  // (8 took the fewest instructions of 4..24 on car vs treader, both rules).
  static constexpr double slack = 8.0;

 private:
  static bool fits(const classic::body& b, const std::vector<aabb>& ref);
  static bool inside(const std::vector<aabb>& boxes, const std::vector<aabb>& ref);
  static void reference(const classic::body& b, std::vector<aabb>& ref);

  bool built_ = false;
  pair_reach reach_ = pair_reach::bounded;
  std::size_t n_links_ = 0;
  std::vector<aabb> mass_ref_, link_end_ref_;  // per mass of each body
  std::vector<aabb> link_boxes_;               // inflated, as of the last rebuild
  std::vector<char> include_;
  box_grid grid_;
  std::vector<std::uint32_t> start_{0}, items_, scratch_;
  std::vector<std::uint32_t> listed_;
  std::vector<char> mark_;
};

}  // namespace soda
