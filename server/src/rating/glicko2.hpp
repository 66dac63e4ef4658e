// Glicko-2 (Glickman, "Example of the Glicko-2 system", 2013) for one match
// at a time: every match is its own rating period, and periods without a
// match do not widen the deviation, because a model never changes.
//
// Ratings are on the Glicko scale (1500 / 350); the algorithm's internal
// scale (mu, phi) stays inside glicko2.cpp. Pure functions, no state.
#pragma once

#include <span>

namespace soda::server::rating {

struct glicko2_parameters {
  double initial_rating = 1500;
  double initial_deviation = 350;
  double initial_volatility = 0.06;
  double tau = 0.5;               // constrains volatility changes
  double min_deviation = 30;      // keeps a long-standing model movable
  double epsilon = 1e-6;          // convergence of the volatility iteration
};

struct glicko2_rating {
  double rating = 1500;
  double deviation = 350;
  double volatility = 0.06;
};

struct game {
  glicko2_rating opponent;  // as it was before the period
  double score = 0;         // 1 win, 0.5 draw, 0 loss
};

// `player` after a rating period of `games` (the general algorithm; the
// ladder uses one game per period).
glicko2_rating update(const glicko2_rating& player, std::span<const game> games,
                      const glicko2_parameters& p = {});

// `player` after one game against `opponent` (both as they were before it).
glicko2_rating update(const glicko2_rating& player, const glicko2_rating& opponent, double score,
                      const glicko2_parameters& p = {});

// The probability that `a` beats `b`, as Glicko-2 expects it.
double expected_score(const glicko2_rating& a, const glicko2_rating& b);

}  // namespace soda::server::rating
