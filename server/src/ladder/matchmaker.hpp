// Who plays whom. Pure functions over a snapshot of the ladder (who is idle,
// which pairings are played, the current fit), so the choice is testable with
// a simulated result oracle and no bouts. Deterministic: ties break on the
// lower id.
//
// The rules (docs/ladder.md): a pairing is played at most once per engine
// version. A newcomer locates itself by bisection over the established
// models; otherwise the idle model with the largest uncertainty plays the
// idle opponent of an unplayed pairing whose predicted result is closest to a
// coin flip. Up to `round_robin_limit` active models every pairing is wanted;
// above it, each model wants `budget` facts. A pairing whose only fact is on
// an older engine version is wanted again, after every unplayed one.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace soda::server::ladder {

enum class pairing_state : std::uint8_t {
  unplayed,  // no fact, nothing booked (or its attempts failed below the limit)
  booked,    // a match is pending
  played,    // a fact on the current engine version
  stale,     // a fact on an older engine version only
  failed,    // gave up after the retry limit: counts as nothing, never retried
};

struct contender {
  std::int64_t id = 0;
  double rating = 1500;       // Elo scale, from the current fit
  double uncertainty = 400;   // one standard deviation, Elo points
  int facts = 0;              // facts the fit counts for it
  bool busy = false;          // in a pending match
};

struct matchmaking_parameters {
  // Up to this many active models the ladder plays every pairing: 64 models
  // are 2,016 matches, about two core-minutes of 60 s arena bouts, and a
  // newcomer costs 63 matches; the table is then exact.
  int round_robin_limit = 64;
  // Above the limit, the facts each model wants: enough that its uncertainty
  // is within a few points of what a round robin would give.
  int budget = 40;
  // A model with fewer facts is provisional, and newcomers locate themselves
  // among the models that have at least this many (the established ones).
  int established_facts = 5;
  // A model locates itself by bisection while it has fewer than
  // ceil(log2(established)) + this many facts and its interval is not empty.
  int locate_extra = 2;
};

struct ladder_view {
  std::vector<contender> models;
  // Per model (dense index as in `models`): its facts as (opponent, score).
  std::vector<std::vector<std::pair<int, double>>> results;
  // Pairings keyed by pair_key(lo index, hi index); absent means unplayed.
  std::unordered_map<std::uint64_t, pairing_state> pairs;
  double log_nu = -1.386294361119890618;  // the fit's draw parameter

  static std::uint64_t pair_key(int a, int b);
  pairing_state state(int a, int b) const;
  // The fit's expected score of a against b.
  double expected(int a, int b) const;
};

struct booking {
  int first = 0, second = 0;  // dense indices; `first` is the model chosen for
  bool locating = false;      // a bisection match of a newcomer
};

// Whether pairing (a, b) is still worth playing, from a's side.
bool wanted(const ladder_view& v, int a, int b, const matchmaking_parameters& p);

// The match idle model `a` should play next: its bisection opponent while it
// locates itself, else the idle opponent closest to a coin flip. Nothing when
// no pairing of it is worth playing now.
std::optional<booking> match_for(const ladder_view& v, int a, const matchmaking_parameters& p = {});

// The next match, or nothing when no idle pairing is worth playing.
std::optional<booking> next_match(const ladder_view& v, const matchmaking_parameters& p = {});

// The bisection opponent of a newcomer: nothing when it is located (or is no
// newcomer); -1 when its next bisection opponent is busy (it waits).
std::optional<int> bisection_opponent(const ladder_view& v, int a, const matchmaking_parameters& p);

// How many pairings the matchmaker still wants played, counting booked ones:
// every one not played or failed up to the round-robin limit; above it, the
// models' unspent budgets (bounded by the pairings left).
long long pairings_wanted(const ladder_view& v, const matchmaking_parameters& p = {});

}  // namespace soda::server::ladder
