// What the ladder plays and how it counts (flags in config.cpp).
#pragma once

#include <string>

#include "soda/ruleset.hpp"
#include "storage/models.hpp"

namespace soda::server::ladder {

struct ladder_settings {
  soda::ruleset ruleset = soda::ruleset::arena;
  int seconds = 60;
  // A model is provisional until it has this many facts (--placement-matches).
  int placement_matches = 5;
  // Matches booked for one pairing before it is marked failed.
  int max_attempts = 3;
  // What a model with no facts shows: the fit's prior.
  double initial_rating = 1500;
  double initial_uncertainty = 400;

  storage::rating_prior prior() const { return {initial_rating, initial_uncertainty}; }
};

}  // namespace soda::server::ladder
