// The broad phase must be invisible: on every ordered pair of real models the
// filtered pass produces exactly the hits of the all-pairs loop, in the same
// order, and so the same trajectory bit for bit.
#include <iostream>

#include <gtest/gtest.h>

#include "soda/classic/simulation.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

struct run {
  std::vector<classic::hit_event> hits;
  std::vector<double> final_positions;
  int score;
};

run play(const model& l, const model& r, bool broad_phase, bool flip_left, bool flip_right) {
  classic::simulation sim(l, &r, 850, flip_left, flip_right, broad_phase);
  run out;
  sim.record_hits(&out.hits);
  while (sim.frame() < frames_for(60)) sim.step();
  for (const auto* b : {&sim.left(), &sim.right()}) {
    out.final_positions.insert(out.final_positions.end(), b->x.begin(), b->x.end());
    out.final_positions.insert(out.final_positions.end(), b->y.begin(), b->y.end());
  }
  out.score = sim.score();
  return out;
}

// One test per left model, so ctest can spread the 392 bouts over the cores.
class BroadPhase : public testing::TestWithParam<std::string> {};

TEST_P(BroadPhase, SameHitsInTheSameOrderAsAllPairs) {
  SODA_REQUIRE_SHARED_MODELS();
  const model l = test::shared_model(GetParam());
  std::size_t total_hits = 0, bouts_with_hits = 0;
  for (const auto& name : test::shared_model_names()) {
    const model r = test::shared_model(name);
    // Models facing each other (the right one's clock reversed) collide more,
    // and differently, than as saved; play both.
    for (const bool flip_right : {false, true}) {
      const run all = play(l, r, false, false, flip_right);
      const run filtered = play(l, r, true, false, flip_right);
      ASSERT_EQ(filtered.hits.size(), all.hits.size()) << l.name << " vs " << r.name;
      ASSERT_TRUE(filtered.hits == all.hits) << l.name << " vs " << r.name;
      ASSERT_TRUE(filtered.final_positions == all.final_positions) << l.name << " vs " << r.name;
      EXPECT_EQ(filtered.score, all.score);
      total_hits += all.hits.size();
      bouts_with_hits += !all.hits.empty();
    }
  }
  std::cout << "  " << l.name << " on the left: " << total_hits << " hits in " << bouts_with_hits
            << " of 28 bouts\n";
}

// Over all left models, most bouts have contact: the comparison is not vacuous.
TEST(BroadPhaseCoverage, MostRealPairsCollide) {
  SODA_REQUIRE_SHARED_MODELS();
  int with_contact = 0;
  const model d = test::shared_model("daintywalker");
  for (const auto& name : test::shared_model_names()) {
    const model r = test::shared_model(name);
    with_contact += !play(d, r, true, false, true).hits.empty();
  }
  EXPECT_GE(with_contact, 10);
}

INSTANTIATE_TEST_SUITE_P(RealModels, BroadPhase,
                         testing::Values("KeniF_triangle", "beast", "car", "carefulslug", "climber",
                                         "daintywalker", "horizontal_line", "monster_truck", "ramp",
                                         "robot", "roller", "treader", "vertical_line", "wheel"),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace soda
