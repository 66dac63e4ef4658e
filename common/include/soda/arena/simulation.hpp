// The arena world: the classic model physics (springs, muscles, friction,
// gravity, speed limit, ground), with the same force order for both models,
// and collisions designed to be fair (docs/arena-rules.md).
//
// Coordinates are relative to the arena centre (x = 0): the left model starts
// with its right edge at -10, the right model with its left edge at +10. A
// mirrored model is reflected x -> -x before placement. Each frame: forces and
// move for both models; contacts of every mass against the other model's
// links, found from one state for both sides; velocity and position solve;
// failsafe; count of tunnelled crossings (0 by construction, measured anyway).
#pragma once

#include <optional>
#include <vector>

#include "soda/arena/contact.hpp"
#include "soda/arena/contact_solver.hpp"
#include "soda/arena/failsafe.hpp"
#include "soda/bout.hpp"
#include "soda/classic/body.hpp"
#include "soda/classic/first_contact.hpp"

namespace soda::arena {

struct side_setup {
  bool mirrored = false;  // reflected x -> -x
  bool inverted = false;  // muscle clock runs backwards
};

class simulation {
 public:
  simulation(const model& left, const model* right, side_setup left_setup, side_setup right_setup,
             contact_params params = {});

  void step();

  int frame() const { return frame_; }
  const classic::body& left() const { return left_; }
  const classic::body& right() const { return right_; }
  const std::optional<first_contact>& contact() const { return contact_.contact(); }
  int score() const;
  int tunnelled() const { return tunnelled_; }
  int failsafe_reverts() const { return failsafe_reverts_; }
  // Frames with at least one contact.
  int contact_frames() const { return contact_frames_; }

 private:
  void collide();

  classic::body left_, right_;
  bool solo_;
  int frame_ = 0;
  int tunnelled_ = 0;
  int failsafe_reverts_ = 0;
  int contact_frames_ = 0;
  classic::first_contact_tracker contact_;
  contact_solver solver_;
  failsafe failsafe_;
  swept_pairs left_pairs_, right_pairs_;
  std::vector<mass_link_pair> scratch_;
  std::vector<contact_point> lc_, rc_;
  std::vector<double> left_before_x_, left_before_y_, right_before_x_, right_before_y_;
  std::vector<char> left_changed_, right_changed_;
};

// The model reflected in the line x = 0 (masses, nodes and initial velocities).
model mirror(const model& m);

}  // namespace soda::arena
