// Who plays whom. Pure functions over a snapshot of the ladder, so the choice
// is testable and the store can run it inside the transaction that books the
// match. Deterministic: ties break on the lower id.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace soda::server::ladder {

struct candidate {
  std::int64_t id = 0;
  double rating = 1500;
  double deviation = 350;
  bool busy = false;  // already in a pending match
  int recent_matches = 0;  // appearances among the ladder's latest matches
  std::vector<std::int64_t> recent_opponents;  // newest first
};

struct matchmaking_parameters {
  // Cost of meeting an opponent again, per time it appears among the recent
  // opponents, in rating points: twice in the last few matches outweighs a
  // 300-point gap.
  double repeat_penalty = 150;
  // Deviation points a model gives up per recent match when the next match
  // is chosen: without it a runaway leader, whose lopsided wins barely
  // shrink its deviation, would be picked again and again.
  double recent_penalty = 15;
};

// The idle model that most needs a match: the largest deviation, less
// recent_penalty per recent match. Null when every model is busy.
const candidate* most_needed(std::span<const candidate> models, const matchmaking_parameters& p = {});

// The next ladder match: the idle model most_needed() picks, against
// the idle model closest to it in rating once repeats are penalised. Nothing
// when fewer than two models are idle.
std::optional<std::pair<std::int64_t, std::int64_t>> next_match(
    std::span<const candidate> models, const matchmaking_parameters& p = {});

// Placement opponents for a new model: `count` distinct models spread over the
// ladder (`ladder` ordered best first), at the midpoints of equal slices, so a
// new model meets the top, the middle and the bottom.
std::vector<std::int64_t> placement_opponents(std::span<const std::int64_t> ladder, int count);

}  // namespace soda::server::ladder
