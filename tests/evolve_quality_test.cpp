// The quality figure: with a fixed seed and a small budget (20
// generations of 24, arena rules, 10-second bouts, against the 14 real
// models), evolution from daintywalker gives a champion that beats
// daintywalker in a match and scores more match points against the 14 than
// daintywalker does. About 15,000 bouts: ~30 s on two quiet cores.
#include <gtest/gtest.h>

#include "evolve/ga.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

TEST(EvolveQuality, TheChampionBeatsDaintywalkerAndScoresMoreAgainstTheFourteen) {
  SODA_REQUIRE_SHARED_MODELS();
#ifdef SODA_SANITIZED
  GTEST_SKIP() << "about 15,000 bouts: left to the optimised builds";
#endif
  std::vector<model> opponents;
  for (const auto& n : test::shared_model_names()) opponents.push_back(test::shared_model(n));
  ASSERT_EQ(opponents.size(), 14u);
  const model dainty = test::shared_model("daintywalker");

  evolve::ga_settings s;
  s.population = 24;
  s.generations = 20;
  s.seed = 1;
  s.threads = 0;
  s.bout.rules = ruleset::arena;
  s.bout.seconds = 10;
  const auto last = evolve::run({dainty}, opponents, s);
  const model& champion = last.population[last.champion].creature;

  double dainty_points = 0, champion_points = 0;
  for (const auto& o : opponents) {
    dainty_points += evolve::match_points(dainty, o, s.bout);
    champion_points += evolve::match_points(champion, o, s.bout);
  }
  EXPECT_GT(evolve::match_points(champion, dainty, s.bout), 0);
  EXPECT_GT(champion_points, dainty_points);
  EXPECT_EQ(champion_points, last.population[last.champion].opponent_points);
  RecordProperty("champion_points", std::to_string(champion_points));
  RecordProperty("daintywalker_points", std::to_string(dainty_points));
  std::cout << "champion " << champion_points << " match points against the 14, daintywalker " << dainty_points
            << "; champion vs daintywalker " << evolve::match_points(champion, dainty, s.bout) << "\n";
}

}  // namespace
}  // namespace soda
