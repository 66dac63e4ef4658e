// A league's table from its played bouts. Pure: the same results give the
// same table, in the same order, on every run.
//
// Points per bout: 3 for a win, 1 for a draw, 0 for a loss. Order: points,
// then head-to-head (the points each model took off the others tied with it
// on points, counted once over the whole tied group), then Sonneborn-Berger
// (the final points of every opponent beaten plus half those of every
// opponent drawn, per bout), then score difference (the sum of the bout
// scores from the model's side), then the lower model id, which is arbitrary
// but never changes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "soda/bout.hpp"

namespace soda::server::leagues {

struct bout_result {
  std::int64_t left = 0, right = 0;  // model ids
  int score = 0;                     // left's points minus right's
  soda::winner winner = soda::winner::draw;
};

struct standing {
  std::int64_t model = 0;
  int played = 0, wins = 0, draws = 0, losses = 0;
  int points = 0;
  int head_to_head = 0;           // points against the models tied on points
  double sonneborn_berger = 0;    // halves only, so exact in a double
  int score_difference = 0;
};

// Entrants without a result still get a row. Results naming a model that is
// not an entrant are ignored.
std::vector<standing> compute_standings(const std::vector<std::int64_t>& entrants,
                                        const std::vector<bout_result>& results);

}  // namespace soda::server::leagues
