// ladder_bench: the ladder's refit after one new fact (issue 13's figures:
// 2,000 models x 40 facts in <= 50 ms, 20,000 x 40 in <= 1 s), warm-started
// from the fit before it, with the cold fit of the same facts as the
// baseline in the same run. docs/ladder.md has the results; build in Release.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "rating/rating_fit.hpp"

namespace {

namespace rating = soda::server::rating;

struct lcg {
  std::uint64_t s;
  double uniform() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

struct synthetic_ladder {
  std::vector<rating::fit_fact> facts;
  std::set<std::pair<int, int>> played;
  std::vector<double> truth;
  lcg rng{12345};

  explicit synthetic_ladder(int n, int facts_per_model) : truth(static_cast<std::size_t>(n)) {
    for (auto& t : truth) t = (rng.uniform() - 0.5) * 6;
    // At most the full round robin (the 27-model case is one, less a pairing).
    const auto pairs = static_cast<std::size_t>(n) * static_cast<std::size_t>(n - 1) / 2;
    const auto target = std::min(pairs - 1, static_cast<std::size_t>(n) * static_cast<std::size_t>(facts_per_model) / 2);
    while (facts.size() < target) add_random();
  }
  rating::fit_fact draw(int i, int j) {
    const auto p = rating::probabilities(truth[static_cast<std::size_t>(i)] - truth[static_cast<std::size_t>(j)], -2.0);
    const double u = rng.uniform();
    return {i, j, u < p.win ? 1.0 : u < p.win + p.draw ? 0.5 : 0.0};
  }
  void add_random() {
    const auto n = static_cast<double>(truth.size());
    const int i = static_cast<int>(rng.uniform() * n), j = static_cast<int>(rng.uniform() * n);
    if (i == j || !played.insert({std::min(i, j), std::max(i, j)}).second) return;
    facts.push_back(draw(i, j));
  }
};

void refit_after_one_fact(benchmark::State& state) {
  synthetic_ladder ladder(static_cast<int>(state.range(0)), 40);
  const auto before = rating::fit(ladder.truth.size(), ladder.facts);
  const auto base = ladder.facts.size();
  int steps = 0, cg = 0;
  for (auto _ : state) {
    state.PauseTiming();
    if (ladder.facts.size() > base) {
      const auto& last = ladder.facts.back();
      ladder.played.erase({std::min(last.i, last.j), std::max(last.i, last.j)});
      ladder.facts.resize(base);
    }
    while (ladder.facts.size() == base) ladder.add_random();
    state.ResumeTiming();
    const auto after = rating::fit(ladder.truth.size(), ladder.facts, &before);
    benchmark::DoNotOptimize(after.strength.data());
    steps = after.newton_steps;
    cg = after.cg_iterations;
  }
  state.counters["newton_steps"] = steps;
  state.counters["cg_iterations"] = cg;
}

void cold_fit(benchmark::State& state) {
  synthetic_ladder ladder(static_cast<int>(state.range(0)), 40);
  for (auto _ : state) {
    const auto f = rating::fit(ladder.truth.size(), ladder.facts);
    benchmark::DoNotOptimize(f.strength.data());
  }
}

}  // namespace

BENCHMARK(refit_after_one_fact)->Arg(27)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(cold_fit)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
