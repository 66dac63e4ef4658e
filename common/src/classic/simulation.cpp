#include "soda/classic/simulation.hpp"

#include <algorithm>

#include "soda/classic/motion.hpp"
#include "soda/classic/muscle_length.hpp"
#include "soda/classic/response.hpp"
#include "soda/classic/score.hpp"
#include "soda/classic/spring_force.hpp"
#include "soda/crossing.hpp"

namespace soda::classic {

namespace {

void spring_forces(body& b) {
  for (const link& s : b.springs) apply_spring_force(b, s, s.rest_length);
}

void muscle_forces(body& b) {
  const wave_angle w = wave_at(b);
  for (const link& s : b.muscles) apply_spring_force(b, s, muscle_length(b, s, w));
}

void clear_forces(body& b) {
  std::fill(b.ax.begin(), b.ax.end(), 0.0);
  std::fill(b.ay.begin(), b.ay.end(), 0.0);
}

}  // namespace

simulation::simulation(const model& left, const model* right, double arena_width, bool flip_left,
                       bool flip_right, bool use_broad_phase)
    : left_(make_body(left, left_shift(left, arena_width))),
      solo_(right == nullptr),
      use_broad_phase_(use_broad_phase) {
  if (right) right_ = make_body(*right, right_shift(*right, arena_width));
  left_.flipped = flip_left;
  right_.flipped = flip_right;
}

void simulation::step() {
  ++frame_;
  clear_forces(left_);
  spring_forces(left_);
  muscle_forces(left_);
  move_masses(left_);
  if (!solo_) {
    clear_forces(right_);
    muscle_forces(right_);
    spring_forces(right_);
    move_masses(right_);
    collide();
  }
  left_.counter += left_.flipped ? -1.0 : 1.0;
  right_.counter += right_.flipped ? -1.0 : 1.0;
}

int simulation::score() const {
  return bout_score(left_.bounds.right, right_.bounds.left, contact_.x_or_zero());
}

void simulation::collide() {
  // Nothing can touch, or cross, while the models' swept extents are apart.
  left_boxes_.compute(left_);
  right_boxes_.compute(right_);
  if (left_.size() == 0 || right_.size() == 0) return;
  if (left_boxes_.extent.max_x < right_boxes_.extent.min_x) return;
  if (use_broad_phase_) {
    left_masses_broad_.prepare(mass_side::left, left_, left_boxes_, right_, right_boxes_);
    right_masses_broad_.prepare(mass_side::right, right_, right_boxes_, left_, left_boxes_);
  }
  // The 2008 engine's own test: the boxes of the moved positions.
  if (!(left_.bounds.right < right_.bounds.left)) {
    collide_masses<mass_side::left>(left_, right_);
    collide_masses<mass_side::right>(right_, left_);
  }
  count_tunnelling();
}

void simulation::count_tunnelling() {
  auto count = [](const body& masses, const body& links, broad_phase& broad, bool filtered) {
    int n = 0;
    auto test = [&](std::size_t m, std::size_t i) {
      const link& s = link_at(links, i);
      const moving_point p = path_of(masses, m);
      const moving_point a = path_of(links, s.a);
      const moving_point b = path_of(links, s.b);
      n += find_crossing(p, a, b).has_value();
    };
    const std::size_t n_links = links.springs.size() + links.muscles.size();
    for (std::size_t m = 0; m < masses.size(); ++m) {
      if (filtered)
        for (const std::uint32_t i : broad.swept_candidates(m)) test(m, i);
      else
        for (std::size_t i = 0; i < n_links; ++i) test(m, i);
    }
    return n;
  };
  const bool filtered = use_broad_phase_ && left_masses_broad_.usable() && right_masses_broad_.usable();
  tunnelled_ += count(left_, right_, left_masses_broad_, filtered) + count(right_, left_, right_masses_broad_, filtered);
}

template <mass_side Side>
void simulation::collide_masses(body& masses, body& links) {
  const std::size_t n_springs = links.springs.size();
  const std::size_t n_links = n_springs + links.muscles.size();
  broad_phase& broad = Side == mass_side::left ? left_masses_broad_ : right_masses_broad_;
  const bool filtered = use_broad_phase_ && broad.usable();
  auto test = [&](std::size_t m, double mx, double my, std::size_t i) {
    const bool is_muscle = i >= n_springs;
    const link& s = is_muscle ? links.muscles[i - n_springs] : links.springs[i];
    const hit h = test_pair<Side>(mx, my, masses, m, links, s, is_muscle);
    if (h.kind == hit_case::none) return;
    contact_.on_hit(frame_, mx);
    if (hits_)
      hits_->push_back({frame_, Side, static_cast<std::uint32_t>(m), static_cast<std::uint32_t>(i), h.kind});
    respond<Side>(h, masses, m, links, s);
  };
  for (std::size_t m = 0; m < masses.size(); ++m) {
    // The 2008 loop captures the mass's position once; its own reverts during
    // the loop do not refresh it.
    const double mx = masses.x[m], my = masses.y[m];
    if (filtered) {
      for (const std::uint32_t i : broad.candidates(m)) test(m, mx, my, i);
    } else {
      for (std::size_t i = 0; i < n_links; ++i) test(m, mx, my, i);
    }
  }
}

}  // namespace soda::classic
