#include "soda/classic/simulation.hpp"

#include "soda/classic/motion.hpp"
#include "soda/classic/response.hpp"
#include "soda/classic/score.hpp"
#include "soda/crossing.hpp"

namespace soda::classic {

simulation::simulation(const model& left, const model* right, double arena_width, bool flip_left,
                       bool flip_right, bool use_broad_phase)
    : left_(make_body(left, left_shift(left, arena_width))),
      left_forces_(left_),
      solo_(right == nullptr),
      use_broad_phase_(use_broad_phase) {
  if (right) right_ = make_body(*right, right_shift(*right, arena_width));
  right_forces_ = link_forces(right_);
  left_.flipped = flip_left;
  right_.flipped = flip_right;
}

void simulation::step() {
  ++frame_;
  left_forces_.apply(left_, true);
  move_masses(left_);
  if (!solo_) {
    right_forces_.apply(right_, false);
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
  // Nothing can touch, or cross, while the models' swept extents are apart;
  // the boxes are only needed when they are not.
  if (left_.size() == 0 || right_.size() == 0) return;
  if (swept_apart(left_, right_)) return;
  left_boxes_.compute(left_);
  right_boxes_.compute(right_);
  if (use_broad_phase_) broad_.prepare(left_, left_boxes_, right_, right_boxes_);
  // The 2008 engine's own test: the boxes of the moved positions.
  const bool pass = !(left_.bounds.right < right_.bounds.left);
  if (pass) {
    collide_masses<mass_side::left>(left_, right_);
    collide_masses<mass_side::right>(right_, left_);
  }
  count_tunnelling(pass);
}

void simulation::count_tunnelling(bool recorded) {
  const bool filtered = use_broad_phase_ && broad_.usable();
  auto count = [&](mass_side side, const body& masses, const body& links) {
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
        for (const std::uint32_t i : broad_.swept_candidates(side, m, recorded)) test(m, i);
      else
        for (std::size_t i = 0; i < n_links; ++i) test(m, i);
    }
    return n;
  };
  tunnelled_ += count(mass_side::left, left_, right_) + count(mass_side::right, right_, left_);
}

template <mass_side Side>
void simulation::collide_masses(body& masses, body& links) {
  const std::size_t n_springs = links.springs.size();
  const std::size_t n_links = n_springs + links.muscles.size();
  const bool filtered = use_broad_phase_ && broad_.usable();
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
      for (const std::uint32_t i : broad_.template candidates<Side>(m)) test(m, mx, my, i);
    } else {
      for (std::size_t i = 0; i < n_links; ++i) test(m, mx, my, i);
    }
  }
}

}  // namespace soda::classic
