#include "soda/arena/contact_solver.hpp"

#include <algorithm>
#include <cmath>

#include "soda/crossing.hpp"

namespace soda::arena {

namespace {

struct impulse {
  double x = 0, y = 0;
};

double max3(int a, int b, int c) { return static_cast<double>(std::max({a, b, c})); }

// The unit normal of segment a->b towards `side` (+1: left of a->b), or false
// for a segment of zero length.
bool normal_towards(int side, point a, point b, double& nx, double& ny) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len = std::sqrt(ex * ex + ey * ey);
  if (len == 0) return false;
  nx = side * (-ey / len);
  ny = side * (ex / len);
  return true;
}

// Adds the impulses of one pass to the deltas, in the fixed order described in
// the header, then applies them with `apply`.
template <class Apply>
void distribute(classic::body& left, classic::body& right, const std::vector<contact_point>& lc,
                const std::vector<contact_point>& rc, const std::vector<impulse>& jl,
                const std::vector<impulse>& jr, std::vector<double>& ldx, std::vector<double>& ldy,
                std::vector<double>& rdx, std::vector<double>& rdy, Apply apply) {
  ldx.assign(left.size(), 0.0);
  ldy.assign(left.size(), 0.0);
  rdx.assign(right.size(), 0.0);
  rdy.assign(right.size(), 0.0);
  auto as_mass = [](const std::vector<contact_point>& cs, const std::vector<impulse>& js, std::vector<double>& dx,
                    std::vector<double>& dy) {
    for (std::size_t k = 0; k < cs.size(); ++k) {
      dx[cs[k].mass] += js[k].x;
      dy[cs[k].mass] += js[k].y;
    }
  };
  auto as_ends = [](const std::vector<contact_point>& cs, const std::vector<impulse>& js, const classic::body& links,
                    std::vector<double>& dx, std::vector<double>& dy) {
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const classic::link& s = link_at(links, cs[k].link);
      const double wa = 1.0 - cs[k].s, wb = cs[k].s;
      dx[s.a] -= wa * js[k].x;
      dy[s.a] -= wa * js[k].y;
      dx[s.b] -= wb * js[k].x;
      dy[s.b] -= wb * js[k].y;
    }
  };
  as_mass(lc, jl, ldx, ldy);
  as_ends(rc, jr, left, ldx, ldy);
  as_mass(rc, jr, rdx, rdy);
  as_ends(lc, jl, right, rdx, rdy);
  apply(left, ldx, ldy);
  apply(right, rdx, rdy);
}

}  // namespace

void contact_solver::count(const classic::body& left, const classic::body& right,
                           const std::vector<contact_point>& lc, const std::vector<contact_point>& rc) {
  left_count_.assign(left.size(), 0);
  right_count_.assign(right.size(), 0);
  auto add = [](const std::vector<contact_point>& cs, const classic::body& links, std::vector<int>& own,
                std::vector<int>& other) {
    for (const contact_point& c : cs) {
      const classic::link& s = link_at(links, c.link);
      ++own[c.mass];
      ++other[s.a];
      ++other[s.b];
    }
  };
  add(lc, right, left_count_, right_count_);
  add(rc, left, right_count_, left_count_);
}

// Jacobi iterations: every contact's impulse from the same state, then all of
// them distributed at once. `impulse_of(c, s, masses, links, w)` gives the
// impulse of contact c (link s), weighted by w = 1/(largest contact count of
// its three masses); `apply` adds the summed deltas to a body.
template <class ImpulseOf, class Apply>
void contact_solver::iterate(classic::body& left, classic::body& right, const std::vector<contact_point>& lc,
                             const std::vector<contact_point>& rc, int iterations, ImpulseOf impulse_of,
                             Apply apply) {
  count(left, right, lc, rc);
  std::vector<impulse> jl(lc.size()), jr(rc.size());
  auto compute = [&](const std::vector<contact_point>& cs, const classic::body& masses, const classic::body& links,
                     const std::vector<int>& mass_count, const std::vector<int>& link_count,
                     std::vector<impulse>& js) {
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const contact_point& c = cs[k];
      const classic::link& s = link_at(links, c.link);
      const double w = 1.0 / max3(mass_count[c.mass], link_count[s.a], link_count[s.b]);
      js[k] = impulse_of(c, s, masses, links, w);
    }
  };
  for (int it = 0; it < iterations; ++it) {
    compute(lc, left, right, left_count_, right_count_, jl);
    compute(rc, right, left, right_count_, left_count_, jr);
    distribute(left, right, lc, rc, jl, jr, left_dx_, left_dy_, right_dx_, right_dy_, apply);
  }
}

void contact_solver::solve_velocities(classic::body& left, classic::body& right,
                                      const std::vector<contact_point>& lc, const std::vector<contact_point>& rc) {
  auto impulse_of = [this](const contact_point& c, const classic::link& s, const classic::body& masses,
                           const classic::body& links, double w) -> impulse {
    // The link's normal at the moment of contact, towards the mass's side.
    const moving_point a = path_of(links, s.a);
    const moving_point b = path_of(links, s.b);
    double nx, ny;
    if (!normal_towards(c.side, a.at(c.t), b.at(c.t), nx, ny)) return {};
    const double wa = 1.0 - c.s, wb = c.s;
    const double rvx = masses.vx[c.mass] - (wa * links.vx[s.a] + wb * links.vx[s.b]);
    const double rvy = masses.vy[c.mass] - (wa * links.vy[s.a] + wb * links.vy[s.b]);
    const double vn = rvx * nx + rvy * ny;
    if (vn >= 0) return {};  // already separating
    const double d = 1.0 + wa * wa + wb * wb;
    const double jn = -(1.0 + params_.restitution) * vn / d;
    const double tx = ny, ty = -nx;
    const double vt = rvx * tx + rvy * ty;
    const double limit = params_.friction * jn;
    const double jt = std::clamp(-vt / d, -limit, limit);
    return {w * (jn * nx + jt * tx), w * (jn * ny + jt * ty)};
  };
  auto add_velocity = [](classic::body& b, const std::vector<double>& dx, const std::vector<double>& dy) {
    for (std::size_t i = 0; i < b.size(); ++i) {
      b.vx[i] += dx[i];
      b.vy[i] += dy[i];
    }
  };
  iterate(left, right, lc, rc, params_.velocity_iterations, impulse_of, add_velocity);
}

void contact_solver::solve_positions(classic::body& left, classic::body& right,
                                     const std::vector<contact_point>& lc, const std::vector<contact_point>& rc) {
  auto impulse_of = [this](const contact_point& c, const classic::link& s, const classic::body& masses,
                           const classic::body& links, double w) -> impulse {
    const double ax = links.x[s.a], ay = links.y[s.a], bx = links.x[s.b], by = links.y[s.b];
    double nx, ny;
    if (!normal_towards(c.side, {ax, ay}, {bx, by}, nx, ny)) return {};
    const double wa = 1.0 - c.s, wb = c.s;
    const double qx = wa * ax + wb * bx, qy = wa * ay + wb * by;
    const double gap = (masses.x[c.mass] - qx) * nx + (masses.y[c.mass] - qy) * ny - params_.slop;
    if (gap >= 0) return {};
    const double d = 1.0 + wa * wa + wb * wb;
    const double lambda = -gap / d * w;
    return {lambda * nx, lambda * ny};
  };
  auto add_position = [](classic::body& b, const std::vector<double>& dx, const std::vector<double>& dy) {
    for (std::size_t i = 0; i < b.size(); ++i) {
      b.x[i] += dx[i];
      b.y[i] += dy[i];
    }
  };
  iterate(left, right, lc, rc, params_.position_iterations, impulse_of, add_position);
}

}  // namespace soda::arena
