#include "soda/solo.hpp"

#include "soda/bout.hpp"
#include "soda/classic/simulation.hpp"

namespace soda {

namespace {

double centroid_x(const classic::body& b) {
  double sum = 0;
  for (const double x : b.x) sum += x;
  return b.size() ? sum / static_cast<double>(b.size()) : 0.0;
}

}  // namespace

double solo_distance(const model& m, int seconds) {
  constexpr double arena_width = 850;
  classic::simulation solo(m, nullptr, arena_width, false, false, false);
  solo.step();
  const double start = centroid_x(solo.left());
  const int frames = frames_for(seconds);
  while (solo.frame() < frames) solo.step();
  return centroid_x(solo.left()) - start;
}

}  // namespace soda
