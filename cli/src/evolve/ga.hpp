// Co-evolution of SodaConstructor creatures (`sodasumo evolve`), without I/O:
// the command (evolve_command.cpp) reads files, prints progress and writes
// results through the callbacks.
//
// Invariants:
// - Fitness of an individual = the sum of its match points against every
//   opponent and every hall-of-fame member: a match is two bouts with the
//   sides swapped, its points are the score as left minus the opponent's
//   score as left (docs/ladder.md). Higher is better.
// - Determinism: every random draw is made by one soda::rng seeded by
//   settings.seed, in the serial breeding step; bouts run on a thread pool but
//   their results are folded in job order. So the same seed gives the same
//   populations and champion whatever `threads` is.
// - A match's points are cached by the two models' canonical hashes: elites
//   and repeated opponents are not replayed. The cache is filled in job order,
//   so it is the same for every thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "soda/bout.hpp"
#include "soda/variation.hpp"

namespace soda::evolve {

struct ga_settings {
  int population = 24;
  int generations = 20;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: one per hardware thread
  bout_settings bout = [] {
    bout_settings s;
    s.rules = ruleset::arena;
    s.seconds = 20;
    return s;
  }();
  int elites = 2;           // the best, carried over unchanged
  int tournament = 3;       // contestants per parent pick
  double crossover_rate = 0.3;
  int max_mutations = 2;    // each child gets 1..max_mutations edits
  int hall_of_fame = 4;     // the most recent distinct champions kept as opponents
  variation_settings variation;
};

struct individual {
  model creature;
  std::string hash;              // canonical_hash
  double fitness = 0;            // match points vs opponents + hall of fame
  double opponent_points = 0;    // vs the given opponents only (comparable across generations)
  std::string origin;            // "seed", "elite", "mutate:add_mass", "crossover+rest_length", "breeder"
};

struct generation_report {
  int generation = 0;  // 0-based
  std::vector<individual> population;  // in breeding order
  std::size_t champion = 0;            // index of the best (first on ties)
  double best = 0, median = 0, mean = 0;
  std::int64_t bouts_played = 0;       // this generation, after the cache
  std::int64_t bouts_cached = 0;
  int failed_variations = 0;           // edits that found no valid child (the parent was kept)
  std::vector<std::string> hall_of_fame;  // hashes, oldest first
};

// Makes the next population from a scored one; returns exactly
// `report.population.size()` models. The built-in breeder is breed() below.
using breeder = std::function<std::vector<model>(const generation_report& report, std::uint64_t seed)>;

struct callbacks {
  std::function<void(const generation_report&)> on_generation;  // after scoring
  std::function<void(std::int64_t done, std::int64_t total)> on_bouts;  // progress within a generation
  breeder breed;  // empty: the built-in one
};

// Elitism and tournament selection, crossover and mutation (variation.hpp).
std::vector<individual> breed(const generation_report& report, const ga_settings& s, rng& r, int& failed);

// Runs the GA; returns the last generation's report (its champion is the result).
generation_report run(const std::vector<model>& seeds, const std::vector<model>& opponents, const ga_settings& s,
                      const callbacks& cb = {});

// Match points of `a` against `b` under `s` (a's score as left minus b's as left).
double match_points(const model& a, const model& b, const bout_settings& s);

}  // namespace soda::evolve
