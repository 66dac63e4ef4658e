#include "soda/arena/simulation.hpp"

#include <algorithm>

#include "soda/classic/ground.hpp"
#include "soda/classic/motion.hpp"
#include "soda/classic/muscle_length.hpp"
#include "soda/classic/score.hpp"
#include "soda/classic/spring_force.hpp"
#include "soda/crossing.hpp"

namespace soda::arena {

namespace {

// The 2008 placement with an arena of width 0: the centre is x = 0.
constexpr double centred = 0.0;

classic::body place(const model& m, side_setup setup, bool is_left) {
  const model placed = setup.mirrored ? mirror(m) : m;
  const double shift = is_left ? classic::left_shift(placed, centred) : classic::right_shift(placed, centred);
  classic::body b = classic::make_body(placed, shift);
  b.flipped = setup.inverted;
  return b;
}

void forces_and_move(classic::body& b) {
  std::fill(b.ax.begin(), b.ax.end(), 0.0);
  std::fill(b.ay.begin(), b.ay.end(), 0.0);
  for (const classic::link& s : b.springs) classic::apply_spring_force(b, s, s.rest_length);
  const classic::wave_angle w = classic::wave_at(b);
  for (const classic::link& s : b.muscles) classic::apply_spring_force(b, s, classic::muscle_length(b, s, w));
  classic::move_masses(b);
}

// The x of a mass at the moment of its contact.
double contact_x(const classic::body& b, const contact_point& c) {
  return b.old_x[c.mass] + c.t * (b.x[c.mass] - b.old_x[c.mass]);
}

// The box of the final positions (the 2008 sentinels have no place here).
void update_bounds(classic::body& b) {
  if (b.size() == 0) return;
  const auto [x0, x1] = std::minmax_element(b.x.begin(), b.x.end());
  const auto [y0, y1] = std::minmax_element(b.y.begin(), b.y.end());
  b.bounds = {*x0, *x1, *y0, *y1};
}

}  // namespace

model mirror(const model& m) {
  model r = m;
  for (auto& p : r.masses) {
    p.x = -p.x;
    p.vx = -p.vx;
  }
  for (auto& p : r.nodes) p.x = -p.x;
  return r;
}

simulation::simulation(const model& left, const model* right, side_setup left_setup,
                       side_setup right_setup, contact_params params)
    : left_(place(left, left_setup, true)), solo_(right == nullptr), solver_(params) {
  if (right) right_ = place(*right, right_setup, false);
}

void simulation::step() {
  ++frame_;
  forces_and_move(left_);
  if (!solo_) {
    forces_and_move(right_);
    collide();
    update_bounds(right_);
  }
  update_bounds(left_);
  left_.counter += left_.flipped ? -1.0 : 1.0;
  right_.counter += right_.flipped ? -1.0 : 1.0;
}

void simulation::collide() {
  find_contacts(left_, right_, left_pairs_, scratch_, lc_);
  find_contacts(right_, left_, right_pairs_, scratch_, rc_);
  if (lc_.empty() && rc_.empty()) return;
  ++contact_frames_;
  if (!contact_.contact()) {
    // Mean x of this frame's contacts; each model's sum on its own, then added.
    double lsum = 0, rsum = 0;
    for (const contact_point& c : lc_) lsum += contact_x(left_, c);
    for (const contact_point& c : rc_) rsum += contact_x(right_, c);
    contact_.on_hit(frame_, (lsum + rsum) / static_cast<double>(lc_.size() + rc_.size()));
  }
  left_before_x_ = left_.x, left_before_y_ = left_.y;
  right_before_x_ = right_.x, right_before_y_ = right_.y;
  solver_.solve_velocities(left_, right_, lc_, rc_);
  solver_.solve_positions(left_, right_, lc_, rc_);
  for (classic::body* b : {&left_, &right_})
    for (double& y : b->y) y = std::max(y, classic::ground_height);
  // Masses the solve moved, and those of every contact: the only pairs whose
  // crossing status can differ from the search above.
  auto changed = [](const classic::body& b, const std::vector<double>& x, const std::vector<double>& y,
                    std::vector<char>& out) {
    out.resize(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) out[i] = b.x[i] != x[i] || b.y[i] != y[i];
  };
  changed(left_, left_before_x_, left_before_y_, left_changed_);
  changed(right_, right_before_x_, right_before_y_, right_changed_);
  for (const contact_point& c : lc_) {
    const classic::link& s = link_at(right_, c.link);
    left_changed_[c.mass] = right_changed_[s.a] = right_changed_[s.b] = 1;
  }
  for (const contact_point& c : rc_) {
    const classic::link& s = link_at(left_, c.link);
    right_changed_[c.mass] = left_changed_[s.a] = left_changed_[s.b] = 1;
  }
  // The failsafe ends on a search that found no crossing: that search is the
  // tunnelling count (tests recount it independently on all pairs).
  const failsafe::outcome f =
      failsafe_.resolve(left_, right_, left_pairs_, right_pairs_, left_changed_, right_changed_);
  failsafe_reverts_ += f.reverted;
  tunnelled_ += f.remaining;
}

int simulation::score() const {
  // No contact: the centre (x = 0) is the contact point. The two distances are
  // rounded alike, so swapping the models negates the score exactly.
  const double c = contact_.contact() ? contact_.contact()->x : 0.0;
  const double s = ((left_.bounds.right - c) + (right_.bounds.left - c)) / 20;
  return classic::truncate_score(s);
}

}  // namespace soda::arena
