// The GA loop (ga.hpp): score a generation against the opponents and the hall
// of fame, report it, breed the next. Bouts go through soda::run_bouts in
// chunks (for progress); everything else is serial and in a fixed order.
#include "evolve/ga.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "soda/bout_batch.hpp"
#include "soda/model_hash.hpp"

namespace soda::evolve {

namespace {

using match_key = std::pair<std::string, std::string>;  // (individual hash, opponent hash)

struct contender {
  const model* creature;
  const std::string* hash;
  bool given;  // one of the opponents passed in (not the hall of fame)
};

individual make_individual(model m, std::string origin) {
  individual i;
  i.hash = canonical_hash(m);
  i.creature = std::move(m);
  i.origin = std::move(origin);
  return i;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::size_t tournament_pick(const std::vector<individual>& pop, int size, rng& r) {
  std::size_t best = r.below(pop.size());
  for (int k = 1; k < size; ++k) {
    const std::size_t c = r.below(pop.size());
    if (pop[c].fitness > pop[best].fitness || (pop[c].fitness == pop[best].fitness && c < best)) best = c;
  }
  return best;
}

class scorer {
 public:
  scorer(const ga_settings& s, const callbacks& cb) : settings_(s), cb_(cb) {}

  // Fills fitness and opponent_points; returns (bouts played, bouts saved by the cache).
  std::pair<std::int64_t, std::int64_t> score(std::vector<individual>& pop, const std::vector<contender>& against) {
    std::vector<bout_job> jobs;
    std::vector<match_key> keys;  // one per pair of jobs
    std::map<match_key, bool> scheduled;
    std::int64_t cached = 0;
    for (const auto& ind : pop) {
      for (const auto& c : against) {
        match_key key{ind.hash, *c.hash};
        if (cache_.count(key) || scheduled.count(key)) {
          cached += 2;
          continue;
        }
        scheduled[key] = true;
        keys.push_back(key);
        jobs.push_back(job(ind.creature, ind.hash, *c.creature, *c.hash));
        jobs.push_back(job(*c.creature, *c.hash, ind.creature, ind.hash));
      }
    }
    // Chunks of whole matches, for the progress bar; the order is the jobs'.
    const std::size_t chunk = 64;
    for (std::size_t begin = 0; begin < jobs.size(); begin += chunk) {
      const std::size_t end = std::min(jobs.size(), begin + chunk);
      const auto results = run_bouts(std::span(jobs).subspan(begin, end - begin), settings_.threads);
      for (std::size_t j = 0; j < results.size(); j += 2)
        cache_[keys[(begin + j) / 2]] = static_cast<double>(results[j].score - results[j + 1].score);
      if (cb_.on_bouts) cb_.on_bouts(static_cast<std::int64_t>(end), static_cast<std::int64_t>(jobs.size()));
    }
    for (auto& ind : pop) {
      ind.fitness = ind.opponent_points = 0;
      for (const auto& c : against) {
        const double p = cache_.at({ind.hash, *c.hash});
        ind.fitness += p;
        if (c.given) ind.opponent_points += p;
      }
    }
    return {static_cast<std::int64_t>(jobs.size()), cached};
  }

 private:
  int natural(const model& m, const std::string& hash) {
    auto it = natural_.find(hash);
    if (it == natural_.end()) it = natural_.emplace(hash, natural_direction(m)).first;
    return it->second;
  }

  bout_job job(const model& l, const std::string& lh, const model& r, const std::string& rh) {
    bout_job j{&l, &r, settings_.bout};
    // The same directions run_bout would compute, found once per creature.
    j.settings.left_natural = natural(l, lh);
    j.settings.right_natural = natural(r, rh);
    return j;
  }

  const ga_settings& settings_;
  const callbacks& cb_;
  std::map<match_key, double> cache_;
  std::map<std::string, int> natural_;
};

void check(const ga_settings& s, std::size_t seeds) {
  if (seeds == 0) throw std::invalid_argument("evolve needs at least one seed model");
  if (s.population < 2) throw std::invalid_argument("the population must hold at least 2 models");
  if (s.generations < 1) throw std::invalid_argument("there must be at least 1 generation");
  if (s.elites < 0 || s.elites >= s.population) throw std::invalid_argument("elites must be fewer than the population");
  if (s.tournament < 1) throw std::invalid_argument("the tournament needs at least 1 contestant");
  if (s.max_mutations < 1) throw std::invalid_argument("max_mutations must be at least 1");
}

}  // namespace

double match_points(const model& a, const model& b, const bout_settings& s) {
  return static_cast<double>(run_bout(a, b, s).score - run_bout(b, a, s).score);
}

std::vector<individual> breed(const generation_report& report, const ga_settings& s, rng& r, int& failed) {
  const auto& pop = report.population;
  std::vector<std::size_t> order(pop.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pop[a].fitness > pop[b].fitness; });
  std::vector<individual> next;
  next.reserve(pop.size());
  for (int e = 0; e < s.elites; ++e) {
    individual i = pop[order[static_cast<std::size_t>(e)]];
    i.origin = "elite";
    next.push_back(std::move(i));
  }
  while (next.size() < pop.size()) {
    const model& first = pop[tournament_pick(pop, s.tournament, r)].creature;
    model child = first;
    std::string origin;
    if (r.chance(s.crossover_rate)) {
      const model& second = pop[tournament_pick(pop, s.tournament, r)].creature;
      auto c = crossover(first, second, r, s.variation);
      if (!c.ok()) ++failed;
      child = std::move(c.child);
      origin = "crossover";
    }
    const int edits = 1 + static_cast<int>(r.below(static_cast<std::size_t>(s.max_mutations)));
    for (int k = 0; k < edits; ++k) {
      auto m = mutate(child, r, s.variation);
      if (!m.ok()) ++failed;
      origin += (origin.empty() ? "" : "+") + std::string(to_string(m.op));
      child = std::move(m.child);
    }
    next.push_back(make_individual(std::move(child), std::move(origin)));
  }
  return next;
}

generation_report run(const std::vector<model>& seeds, const std::vector<model>& opponents, const ga_settings& s,
                      const callbacks& cb) {
  check(s, seeds.size());
  rng r(s.seed);
  int failed = 0;
  std::vector<individual> pop;
  for (int i = 0; i < s.population; ++i) {
    const model& seed = seeds[static_cast<std::size_t>(i) % seeds.size()];
    if (static_cast<std::size_t>(i) < seeds.size()) {
      pop.push_back(make_individual(seed, "seed"));
      continue;
    }
    auto m = mutate(seed, r, s.variation);
    if (!m.ok()) ++failed;
    pop.push_back(make_individual(std::move(m.child), "mutate:" + std::string(to_string(m.op))));
  }

  std::vector<std::string> opponent_hashes;
  for (const auto& o : opponents) opponent_hashes.push_back(canonical_hash(o));
  std::vector<std::pair<std::string, model>> hall;  // oldest first
  scorer sc(s, cb);
  generation_report report;
  for (int g = 0; g < s.generations; ++g) {
    std::vector<contender> against;
    for (std::size_t i = 0; i < opponents.size(); ++i) against.push_back({&opponents[i], &opponent_hashes[i], true});
    for (const auto& [h, m] : hall) against.push_back({&m, &h, false});

    report = generation_report{};
    report.generation = g;
    report.failed_variations = failed;
    const auto [played, cached] = sc.score(pop, against);
    report.bouts_played = played;
    report.bouts_cached = cached;
    report.population = std::move(pop);
    std::vector<double> f;
    for (const auto& i : report.population) f.push_back(i.fitness);
    report.champion = static_cast<std::size_t>(std::max_element(f.begin(), f.end()) - f.begin());
    report.best = f[report.champion];
    report.median = median_of(f);
    report.mean = std::accumulate(f.begin(), f.end(), 0.0) / static_cast<double>(f.size());

    const individual& champ = report.population[report.champion];
    if (std::none_of(hall.begin(), hall.end(), [&](const auto& h) { return h.first == champ.hash; })) {
      hall.emplace_back(champ.hash, champ.creature);
      if (static_cast<int>(hall.size()) > s.hall_of_fame) hall.erase(hall.begin());
      if (s.hall_of_fame <= 0) hall.clear();
    }
    for (const auto& h : hall) report.hall_of_fame.push_back(h.first);
    if (cb.on_generation) cb.on_generation(report);
    if (g + 1 == s.generations) break;

    failed = 0;
    if (cb.breed) {
      std::vector<model> children = cb.breed(report, r.next());
      if (children.size() != report.population.size())
        throw std::runtime_error("the breeder returned " + std::to_string(children.size()) + " models, not " +
                                 std::to_string(report.population.size()));
      pop.clear();
      for (auto& c : children) pop.push_back(make_individual(std::move(c), "breeder"));
    } else {
      pop = breed(report, s, r, failed);
    }
  }
  return report;
}

}  // namespace soda::evolve
