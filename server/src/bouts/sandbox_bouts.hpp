// Bouts that are played and never stored: previews (POST /api/preview) and
// evaluations (POST /api/evaluate). Pure functions over loaded models, so the
// server, its tests and the benchmark play them the same way; each call runs
// on the calling thread (a sandbox thread, never an IO thread) and checks
// `cancel` every frame, throwing sandbox_cancelled once it turns true.
//
// A preview without an opponent is a solo walk: the right side is `nobody()`,
// a model without masses or links, so the replay holds the previewed model
// alone (its right side has 0 masses) and run_bout(model, nobody(), ...)
// gives the same trajectory hash. Nothing touches the model then, so its
// positions are exactly those of a solo run (tests/server pin this). The
// trailer's score and winner of such a bout mean nothing (the score of a box
// against no box) and the player should not show them.
//
// Distance walked: the centroid's x after the last frame less its x when
// placed (frame 0), in engine units, + is right, of the model alone and as
// saved (neither inverted nor mirrored) under the same rules and seconds.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "soda/bout.hpp"
#include "soda/model.hpp"
#include "storage/records.hpp"

namespace soda::server::bouts {

struct sandbox_cancelled {};

// A model with its natural walking direction (+1 right, -1 left), known or computed.
struct sandbox_model {
  std::shared_ptr<const soda::model> model;
  int natural_direction = 1;
};

// The empty model a solo preview meets.
const soda::model& nobody();

// Parses nothing and stores nothing: runs the 60 s classic solo run of
// soda::natural_direction (the costly part of a preview of a new model).
sandbox_model with_natural_direction(std::shared_ptr<const soda::model> m);

struct preview_settings {
  soda::ruleset rules = soda::ruleset::arena;
  int seconds = 10;
  // Unset: as-saved without an opponent (the creature walks as built, and
  // nobody is not turned either), auto with one (each side faces the other,
  // as in POST /api/bouts).
  std::optional<soda::direction> left, right;
};

struct preview_output {
  std::vector<std::uint8_t> replay;  // the replay file (docs/replay-format.md)
  double distance = 0;               // solo, see above
  int natural_direction = 1;
  soda::bout_result result;
};

// `opponent` null: a solo walk against nobody().
soda::bout_settings preview_bout_settings(const sandbox_model& subject, const sandbox_model* opponent,
                                          const preview_settings& s);
preview_output play_preview(const sandbox_model& subject, const sandbox_model* opponent,
                            const preview_settings& s, const std::atomic<bool>& cancel);

// The solo distance (above) of `m` alone.
double solo_distance(const soda::model& m, soda::ruleset rules, int seconds,
                     const std::atomic<bool>& cancel);

// ---- evaluations

struct evaluation_settings {
  soda::ruleset rules = soda::ruleset::arena;
  int seconds = 20;
};

struct evaluation_opponent {
  storage::row_id id = 0;
  sandbox_model model;
};

// One candidate against one opponent: a match as the ladder plays it (two
// legs, automatic directions). legs[0] has the candidate on the left, legs[1]
// on the right; `points` are the candidate's match points (docs/ladder.md):
// its margin in legs[0] less the left side's margin in legs[1].
struct evaluation_match {
  storage::row_id opponent = 0;
  std::array<soda::bout_result, 2> legs;
  int points = 0;
};

struct candidate_evaluation {
  std::vector<evaluation_match> matches;  // in the order of the opponents
  int points = 0;                         // summed over them
};

// Candidates in order, each against every opponent in order.
std::vector<candidate_evaluation> evaluate(std::span<const sandbox_model> candidates,
                                           std::span<const evaluation_opponent> opponents,
                                           const evaluation_settings& s,
                                           const std::atomic<bool>& cancel);

}  // namespace soda::server::bouts
