#include "soda/crossing.hpp"

namespace soda {

namespace {

constexpr int bisection_steps = 40;  // 2^-40 of a frame

double cross_at(const moving_point& p, const moving_point& a, const moving_point& b, double t) {
  const point pp = p.at(t), pa = a.at(t), pb = b.at(t);
  return (pb.x - pa.x) * (pp.y - pa.y) - (pb.y - pa.y) * (pp.x - pa.x);
}

}  // namespace

std::optional<crossing> locate_crossing(const moving_point& p, const moving_point& a, const moving_point& b,
                                        int before) {
  // Bisection on the sign, oriented so that `lo` keeps the starting side.
  double lo = 0, hi = 1;
  for (int i = 0; i < bisection_steps; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double c = cross_at(p, a, b, mid);
    const int s = (c > 0) - (c < 0);
    if (s == before) lo = mid;
    else hi = mid;
  }
  const double t = 0.5 * (lo + hi);
  const point pp = p.at(t), pa = a.at(t), pb = b.at(t);
  const double ex = pb.x - pa.x, ey = pb.y - pa.y;
  const double len2 = ex * ex + ey * ey;
  if (len2 == 0) return std::nullopt;
  const double s = ((pp.x - pa.x) * ex + (pp.y - pa.y) * ey) / len2;
  if (s < 0 || s > 1) return std::nullopt;
  return crossing{t, s, before};
}

}  // namespace soda
