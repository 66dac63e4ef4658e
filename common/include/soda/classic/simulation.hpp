// The classic (2008) world: two models, one frame at a time.
//
// Frame order, as the 2008 engine: clear forces; left model springs then
// muscles, move; right model muscles then springs, move; collisions (every left
// mass against the right model's springs then muscles, then every right mass
// against the left model's); frame count and muscle clocks advance.
// A solo world (no right model) skips collisions.
#pragma once

#include <optional>
#include <vector>

#include "soda/bout.hpp"
#include "soda/classic/body.hpp"
#include "soda/classic/broad_phase.hpp"
#include "soda/classic/detection.hpp"
#include "soda/classic/first_contact.hpp"
#include "soda/classic/link_forces.hpp"
#include "soda/swept_pairs.hpp"

namespace soda::classic {

struct hit_event {
  int frame;
  mass_side side;     // which model the mass belongs to
  std::uint32_t mass;
  std::uint32_t link; // springs first, then muscles
  hit_case kind;
  bool operator==(const hit_event&) const = default;
};

class simulation {
 public:
  simulation(const model& left, const model* right, double arena_width, bool flip_left,
             bool flip_right, bool use_broad_phase);

  void step();

  int frame() const { return frame_; }
  const body& left() const { return left_; }
  const body& right() const { return right_; }
  const std::optional<first_contact>& contact() const { return contact_.contact(); }
  int score() const;
  // Crossings of a mass through a link that ended a frame (reverts applied):
  // not part of the 2008 rules, measured for comparison with arena.
  int tunnelled() const { return tunnelled_; }

  // Appends every hit, in the order the pass handles them (for tests).
  void record_hits(std::vector<hit_event>* out) { hits_ = out; }

 private:
  void collide();
  void count_tunnelling(bool recorded);
  template <mass_side Side>
  void collide_masses(body& masses, body& links);

  body left_, right_;
  link_forces left_forces_, right_forces_;
  bool solo_;
  bool use_broad_phase_;
  int frame_ = 0;
  int tunnelled_ = 0;
  first_contact_tracker contact_;

  broad_phase broad_;
  mass_boxes left_boxes_, right_boxes_;
  std::vector<hit_event>* hits_ = nullptr;
};

}  // namespace soda::classic
