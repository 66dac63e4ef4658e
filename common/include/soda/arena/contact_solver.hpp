// The arena collision response (docs/arena-rules.md).
//
// Each contact couples three unit masses: the mass M and the link ends a, b,
// with the contact point q = (1-s) a + s b. An impulse J acts on M and -J is
// shared by a and b as (1-s) and s, so linear momentum is conserved exactly in
// real arithmetic. Velocities: normal restitution and Coulomb friction.
// Positions: M is put back on its own side of the link, `slop` away, by moving
// M and the ends along the link's normal in the same proportions.
//
// Order independence: every contact of a pass is computed from the same state
// (Jacobi) and the sums run per model in a fixed order (first the contacts
// where the mass is M, then those where it is a link end), so neither model is
// favoured and mirrored inputs give mirrored outputs bit for bit. A mass in n
// contacts takes 1/n of each (the largest n of the three masses involved).
#pragma once

#include <vector>

#include "soda/arena/contact.hpp"
#include "soda/classic/body.hpp"

namespace soda::arena {

struct contact_params {
  double restitution = 0.2;  // normal speed kept after a hit
  double friction = 0.5;     // Coulomb coefficient, tangential impulse <= friction * normal
  // px left between a mass and a link after correction. Thinner, and
  // corrections land so close to the line that the next ones push masses back
  // across it (car vs treader needs the failsafe 1.8x as often at 0.01 px);
  // thicker, and resting contacts re-cross every frame (climber vs
  // monster_truck: 4.6x as often at 0.1 px). Measured in docs/arena-rules.md.
  double slop = 0.03;
  int velocity_iterations = 4;
  int position_iterations = 8;
};

class contact_solver {
 public:
  explicit contact_solver(contact_params p = {}) : params_(p) {}

  // `lc`: contacts of left masses against right links; `rc`: the reverse.
  void solve_velocities(classic::body& left, classic::body& right, const std::vector<contact_point>& lc,
                        const std::vector<contact_point>& rc);
  void solve_positions(classic::body& left, classic::body& right, const std::vector<contact_point>& lc,
                       const std::vector<contact_point>& rc);

  const contact_params& params() const { return params_; }

 private:
  template <class ImpulseOf, class Apply>
  void iterate(classic::body& left, classic::body& right, const std::vector<contact_point>& lc,
               const std::vector<contact_point>& rc, int iterations, ImpulseOf impulse_of, Apply apply);
  void count(const classic::body& left, const classic::body& right, const std::vector<contact_point>& lc,
             const std::vector<contact_point>& rc);

  contact_params params_;
  std::vector<int> left_count_, right_count_;
  std::vector<double> left_dx_, left_dy_, right_dx_, right_dy_;
};

}  // namespace soda::arena
