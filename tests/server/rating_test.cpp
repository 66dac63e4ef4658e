// The ladder's fit (rating/rating_fit) against an independent fit of the same
// facts, and the matchmaker (ladder/matchmaker) against a simulated result
// oracle: no bouts, no server.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "ladder/matchmaker.hpp"
#include "rating/rating_fit.hpp"

namespace {

using soda::server::ladder::booking;
using soda::server::ladder::ladder_view;
using soda::server::ladder::matchmaking_parameters;
using soda::server::ladder::pairing_state;
using soda::server::rating::fit_fact;
using soda::server::rating::fit_parameters;
using soda::server::rating::fit_result;
namespace rating = soda::server::rating;
namespace ladder = soda::server::ladder;

// A small deterministic generator, so the tests need no seed plumbing.
struct lcg {
  std::uint64_t s;
  double uniform() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

// The same posterior written out plainly from Davidson's probabilities,
// maximised by plain gradient ascent: nothing shared with rating_fit.cpp
// but the parameters.
struct plain_fit {
  std::vector<double> theta;
  double eta = 0;
};

plain_fit gradient_ascent(std::size_t n, const std::vector<fit_fact>& facts, const fit_parameters& p) {
  const double sd = p.prior_sd * std::log(10.0) / 400;
  const double tau = 1 / (sd * sd);
  const double tau_eta = 1 / (p.draw_prior_sd * p.draw_prior_sd);
  plain_fit f{std::vector<double>(n, 0), p.draw_prior_mean};
  std::vector<int> degree(n, 0);
  for (const auto& x : facts) {
    ++degree[static_cast<std::size_t>(x.i)];
    ++degree[static_cast<std::size_t>(x.j)];
  }
  const double lr = 1.0 / (tau + 0.5 * *std::max_element(degree.begin(), degree.end()));
  const double lr_eta = 1.0 / (tau_eta + static_cast<double>(facts.size()));
  std::vector<double> g(n);
  for (int it = 0; it < 2000000; ++it) {
    std::fill(g.begin(), g.end(), 0.0);
    double g_eta = 0;
    const double nu = std::exp(f.eta);
    for (const auto& x : facts) {
      const double pi = std::exp(f.theta[static_cast<std::size_t>(x.i)]);
      const double pj = std::exp(f.theta[static_cast<std::size_t>(x.j)]);
      const double tie = nu * std::sqrt(pi * pj);
      const double den = pi + pj + tie;
      // d/d theta_i of log P(observed): the score less its expectation.
      const double expected = (pi + tie / 2) / den;
      g[static_cast<std::size_t>(x.i)] += x.score - expected;
      g[static_cast<std::size_t>(x.j)] -= x.score - expected;
      g_eta += (x.score == 0.5 ? 1.0 : 0.0) - tie / den;
    }
    double worst = std::abs(g_eta - (f.eta - p.draw_prior_mean) * tau_eta);
    for (std::size_t i = 0; i < n; ++i) {
      g[i] -= tau * f.theta[i];
      worst = std::max(worst, std::abs(g[i]));
    }
    if (worst < 1e-11) break;
    for (std::size_t i = 0; i < n; ++i) f.theta[i] += lr * g[i];
    f.eta += lr_eta * (g_eta - (f.eta - p.draw_prior_mean) * tau_eta);
  }
  return f;
}

std::vector<fit_fact> random_facts(std::size_t n, int per_model, lcg& rng,
                                   const std::vector<double>& truth) {
  std::vector<fit_fact> out;
  std::set<std::pair<int, int>> seen;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < per_model / 2; ++k) {
      const int j = static_cast<int>(rng.uniform() * static_cast<double>(n));
      const int a = static_cast<int>(i);
      if (j == a || !seen.insert({std::min(a, j), std::max(a, j)}).second) continue;
      const auto pr = rating::probabilities(truth[i] - truth[static_cast<std::size_t>(j)], std::log(0.3));
      const double u = rng.uniform();
      out.push_back({a, j, u < pr.win ? 1.0 : u < pr.win + pr.draw ? 0.5 : 0.0});
    }
  }
  return out;
}

TEST(RatingFit, EqualsAnIndependentGradientAscentFitToATenthOfAPoint) {
  lcg rng{42};
  const std::size_t n = 30;
  std::vector<double> truth(n);
  for (auto& t : truth) t = (rng.uniform() - 0.5) * 4;
  const auto facts = random_facts(n, 12, rng, truth);
  ASSERT_GT(facts.size(), 100u);
  ASSERT_TRUE(std::any_of(facts.begin(), facts.end(), [](const fit_fact& f) { return f.score == 0.5; }));

  const fit_parameters p;
  const auto fitted = rating::fit(n, facts, nullptr, p);
  EXPECT_TRUE(fitted.converged);
  const auto plain = gradient_ascent(n, facts, p);
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double independent = 1500 + plain.theta[i] * 400 / std::log(10.0);
    EXPECT_NEAR(fitted.rating(i), independent, 0.1) << "model " << i;
    mean += fitted.rating(i) / static_cast<double>(n);
  }
  EXPECT_NEAR(std::exp(fitted.log_nu), std::exp(plain.eta), 1e-4);
  EXPECT_NEAR(mean, 1500, 1e-6);  // the prior's mean, exactly at the optimum

  // A warm start from another fit ends at the same point.
  auto more = facts;
  more.push_back({0, 29, 1});
  const auto cold = rating::fit(n, more, nullptr, p);
  const auto warm = rating::fit(n, more, &fitted, p);
  EXPECT_LT(warm.newton_steps, cold.newton_steps);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(warm.rating(i), cold.rating(i), 1e-6);
}

TEST(RatingFit, AnUnbeatenModelGetsAFiniteRatingAtTheTop) {
  std::vector<fit_fact> facts;
  for (int j = 1; j < 8; ++j) facts.push_back({0, j, 1});
  for (int j = 1; j < 7; ++j) facts.push_back({j, j + 1, 0.5});
  const auto f = rating::fit(8, facts);
  ASSERT_TRUE(f.converged);
  EXPECT_TRUE(std::isfinite(f.rating(0)));
  for (std::size_t j = 1; j < 8; ++j) EXPECT_GT(f.rating(0), f.rating(j) + 100);
  EXPECT_LT(f.rating(0), 1500 + 3 * 400);
  EXPECT_GT(f.expected(0, 1), 0.5);
  EXPECT_NEAR(f.expected(0, 1) + f.expected(1, 0), 1, 1e-12);
}

TEST(RatingFit, NoFactsLeavesThePrior) {
  const auto f = rating::fit(3, {});
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(f.rating(i), 1500);
    EXPECT_NEAR(f.uncertainty(i), 400, 1e-9);
  }
}

TEST(RatingFit, TheLaplaceVarianceIsTheInverseHessianDiagonal) {
  // Two models, one draw: H = [[t+w, -w], [-w, t+w]], so (H^-1)_00 = (t+w) / (t (t + 2w)).
  const fit_fact facts[] = {{0, 1, 0.5}};
  const auto f = rating::fit(2, facts);
  const double sd = 400 / rating::elo_per_unit, t = 1 / (sd * sd);
  const auto pr = rating::probabilities(0, f.log_nu);
  const double nu = std::exp(f.log_nu);
  const double w = (2 + nu) / (2 * (2 + nu) * (2 + nu));  // dE/dd at d = 0
  (void)pr;
  EXPECT_NEAR(f.variance[0], (t + w) / (t * (t + 2 * w)), 1e-9);

  // The sparse approximation is a lower bound close to the exact value.
  lcg rng{7};
  std::vector<double> truth(60);
  for (auto& x : truth) x = rng.uniform() * 3;
  const auto many = random_facts(60, 10, rng, truth);
  const auto exact = rating::fit(60, many);
  fit_parameters approx_p;
  approx_p.exact_variance_limit = 0;
  const auto approx = rating::fit(60, many, nullptr, approx_p);
  for (std::size_t i = 0; i < 60; ++i) {
    EXPECT_LE(approx.variance[i], exact.variance[i] * (1 + 1e-9));
    EXPECT_GT(approx.variance[i], 0.6 * exact.variance[i]);
  }
}

// ---- the matchmaker, with a result oracle

struct simulation {
  std::vector<double> truth;  // natural-log strengths
  std::vector<fit_fact> facts;
  fit_result fit;
  ladder_view view;
  matchmaking_parameters mm;
  std::uint64_t salt = 1;
  bool noisy = true;  // Davidson-distributed results; else the stronger wins, equals draw

  explicit simulation(std::vector<double> t) : truth(std::move(t)) {
    view.models.resize(truth.size());
    view.results.resize(truth.size());
    for (std::size_t i = 0; i < truth.size(); ++i) view.models[i].id = static_cast<std::int64_t>(i + 1);
    refit();
  }
  // Deterministic like a bout: the same pair always gives the same result.
  double oracle(int a, int b) const {
    if (!noisy) {
      const double d = truth[static_cast<std::size_t>(a)] - truth[static_cast<std::size_t>(b)];
      return d > 0.02 ? 1.0 : d < -0.02 ? 0.0 : 0.5;
    }
    lcg r{salt * 1000003 + static_cast<std::uint64_t>(std::min(a, b)) * 7919 +
          static_cast<std::uint64_t>(std::max(a, b))};
    r.uniform();
    const auto pr = rating::probabilities(truth[static_cast<std::size_t>(std::min(a, b))] -
                                              truth[static_cast<std::size_t>(std::max(a, b))],
                                          std::log(0.1));
    const double u = r.uniform();
    const double lo_score = u < pr.win ? 1.0 : u < pr.win + pr.draw ? 0.5 : 0.0;
    return a < b ? lo_score : 1 - lo_score;
  }
  void refit() {
    fit = rating::fit(truth.size(), facts, fit.strength.empty() ? nullptr : &fit);
    view.log_nu = fit.log_nu;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      view.models[i].rating = fit.rating(i);
      view.models[i].uncertainty = fit.uncertainty(i);
    }
  }
  void play(int a, int b, bool fit_now = true) {
    ASSERT_NE(view.state(a, b), pairing_state::played) << a << " v " << b << " twice";
    const double s = oracle(a, b);
    facts.push_back({a, b, s});
    view.pairs[ladder_view::pair_key(a, b)] = pairing_state::played;
    view.results[static_cast<std::size_t>(a)].emplace_back(b, s);
    view.results[static_cast<std::size_t>(b)].emplace_back(a, 1 - s);
    ++view.models[static_cast<std::size_t>(a)].facts;
    ++view.models[static_cast<std::size_t>(b)].facts;
    if (fit_now) refit();
  }
};

TEST(Matchmaker, ASmallLadderPlaysTheFullRoundRobinOnceThenStops) {
  std::vector<double> truth(20);
  for (std::size_t i = 0; i < truth.size(); ++i) truth[i] = std::sin(static_cast<double>(i)) * 2;
  simulation sim(truth);
  int played = 0;
  // Three workers' worth of matches in flight at a time.
  while (true) {
    std::vector<booking> batch;
    for (int k = 0; k < 3; ++k) {
      const auto b = ladder::next_match(sim.view, sim.mm);
      if (!b) break;
      batch.push_back(*b);
      sim.view.models[static_cast<std::size_t>(b->first)].busy = true;
      sim.view.models[static_cast<std::size_t>(b->second)].busy = true;
      sim.view.pairs[ladder_view::pair_key(b->first, b->second)] = pairing_state::booked;
    }
    if (batch.empty()) break;
    for (const auto& b : batch) {
      sim.view.pairs.erase(ladder_view::pair_key(b.first, b.second));
      sim.view.models[static_cast<std::size_t>(b.first)].busy = false;
      sim.view.models[static_cast<std::size_t>(b.second)].busy = false;
      sim.play(b.first, b.second);
      ++played;
    }
  }
  EXPECT_EQ(played, 20 * 19 / 2);
  EXPECT_EQ(ladder::pairings_wanted(sim.view, sim.mm), 0);
}

TEST(Matchmaker, ANewcomerLocatesItselfInAboutLog2NMatches) {
  constexpr int n = 1000;
  // Not above everyone: an unbeaten model has no place to find, only the
  // prior's bound (RatingFit.AnUnbeatenModelGetsAFiniteRatingAtTheTop).
  for (const double newcomer : {-2.5, -0.7, 0.0, 1.1, 2.6}) {
    std::vector<double> truth(n + 1);
    lcg rng{static_cast<std::uint64_t>(newcomer * 100 + 1000)};
    for (int i = 0; i < n; ++i) truth[static_cast<std::size_t>(i)] = (rng.uniform() - 0.5) * 6;
    truth[n] = newcomer;
    simulation sim(truth);
    // Results that follow the synthetic ratings, as a ladder of consistent
    // creatures would give; the noisy oracle's own spread would swamp the test.
    sim.noisy = false;
    // The established ladder: 40 facts per model, against random opponents.
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 20; ++k) {
        const int j = static_cast<int>(rng.uniform() * n);
        if (j != i && sim.view.state(i, j) == pairing_state::unplayed) sim.play(i, j, false);
      }
    }
    sim.refit();
    std::vector<double> trail;
    while (true) {
      // The newcomer's own sequence of matches.
      const auto b = ladder::match_for(sim.view, n, sim.mm);
      ASSERT_TRUE(b);
      sim.play(b->first, b->second);
      trail.push_back(sim.fit.rating(n));
      if (sim.view.models[n].facts >= sim.mm.budget) break;
    }
    const double final_rating = trail.back(), final_pm = sim.fit.uncertainty(n);
    const auto within = static_cast<std::size_t>(std::ceil(std::log2(n))) + 5;
    std::string path;
    for (double r : trail) path += std::to_string(static_cast<int>(r)) + " ";
    // It reaches its final rating's band within log2(N) + 5 matches, and
    // after that many is still near it (neighbours' results move it a little).
    std::size_t reached = 0;
    while (reached < trail.size() && std::abs(trail[reached] - final_rating) > final_pm) ++reached;
    EXPECT_LT(reached, within) << "newcomer " << newcomer << ": " << path;
    EXPECT_NEAR(trail[within - 1], final_rating, 2 * final_pm)
        << "newcomer " << newcomer << " after " << within << " matches: " << path;
    std::printf("newcomer %+.1f: within the final %.0f +- %.0f after %zu matches; after %zu: %.0f\n",
                newcomer, final_rating, final_pm, reached + 1, within, trail[within - 1]);
    EXPECT_FALSE(ladder::match_for(sim.view, n, sim.mm)) << "its budget is spent";
  }
}

TEST(Matchmaker, BisectionStartsAtTheMedianAndHalvesTheInterval) {
  std::vector<double> truth(65);
  for (int i = 0; i < 64; ++i) truth[static_cast<std::size_t>(i)] = (i - 32) * 0.1;
  truth[64] = 2.5;  // better than everyone
  simulation sim(truth);
  for (int i = 0; i < 64; ++i) {
    for (int j = i + 1; j < 64; j += 5) sim.play(i, j, false);
  }
  sim.refit();
  const auto first = ladder::bisection_opponent(sim.view, 64, sim.mm);
  ASSERT_TRUE(first && *first >= 0);
  std::vector<double> ratings;
  for (int i = 0; i < 64; ++i) ratings.push_back(sim.fit.rating(static_cast<std::size_t>(i)));
  std::sort(ratings.begin(), ratings.end(), std::greater<>());
  EXPECT_EQ(sim.fit.rating(static_cast<std::size_t>(*first)), ratings[32]);
  sim.salt = 0;
  sim.play(64, *first);
  const auto second = ladder::bisection_opponent(sim.view, 64, sim.mm);
  ASSERT_TRUE(second && *second >= 0);
  if (sim.oracle(64, *first) == 1) {
    EXPECT_GT(sim.fit.rating(static_cast<std::size_t>(*second)),
              sim.fit.rating(static_cast<std::size_t>(*first)));
  }
}

TEST(Matchmaker, PrefersCoinFlipsReplaysStaleFactsLastAndNeedsTwoIdleModels) {
  ladder_view v;
  v.models = {{1, 1500, 100, 9, false}, {2, 1900, 80, 9, false}, {3, 1520, 80, 9, false},
              {4, 1505, 350, 9, true}};
  v.results.resize(4);
  auto m = ladder::next_match(v);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->first, 0);   // 4 is less certain but busy
  EXPECT_EQ(m->second, 2);  // 20 points away: closest to a coin flip
  v.pairs[ladder_view::pair_key(0, 2)] = pairing_state::stale;
  EXPECT_EQ(ladder::next_match(v)->second, 1);  // unplayed first, even 400 points away
  v.pairs[ladder_view::pair_key(0, 1)] = pairing_state::played;
  EXPECT_EQ(ladder::next_match(v)->second, 2);  // then the stale replay
  v.pairs[ladder_view::pair_key(0, 2)] = pairing_state::failed;
  v.pairs[ladder_view::pair_key(1, 2)] = pairing_state::played;
  EXPECT_FALSE(ladder::next_match(v));  // failed counts as nothing, and is not retried
  EXPECT_FALSE(ladder::next_match(ladder_view{}));
}

}  // namespace
