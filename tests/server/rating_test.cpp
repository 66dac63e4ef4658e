// Glicko-2 against the worked example in Glickman's paper, and the matchmaker's choices.
#include <gtest/gtest.h>

#include "ladder/matchmaker.hpp"
#include "rating/glicko2.hpp"

namespace {

using soda::server::rating::glicko2_rating;

TEST(Glicko2, MatchesThePapersExample) {
  const glicko2_rating player{1500, 200, 0.06};
  const soda::server::rating::game games[] = {
      {{1400, 30, 0.06}, 1}, {{1550, 100, 0.06}, 0}, {{1700, 300, 0.06}, 0}};
  const auto r = soda::server::rating::update(player, games);
  EXPECT_NEAR(r.rating, 1464.06, 0.01);
  EXPECT_NEAR(r.deviation, 151.52, 0.01);
  EXPECT_NEAR(r.volatility, 0.05999, 0.00001);
}

TEST(Glicko2, AWinRaisesALossLowersAndTheSumIsAboutKept) {
  const glicko2_rating a{1500, 350, 0.06}, b{1500, 350, 0.06};
  const auto wa = soda::server::rating::update(a, b, 1);
  const auto lb = soda::server::rating::update(b, a, 0);
  EXPECT_GT(wa.rating, 1500);
  EXPECT_LT(lb.rating, 1500);
  EXPECT_NEAR(wa.rating + lb.rating, 3000, 1e-9);  // symmetric when both start equal
  EXPECT_LT(wa.deviation, 350);
  const auto d = soda::server::rating::update(a, b, 0.5);
  EXPECT_NEAR(d.rating, 1500, 1e-9);
}

TEST(Glicko2, DeviationStaysWithinItsBounds) {
  glicko2_rating a{1500, 350, 0.06};
  const glicko2_rating b{1500, 30, 0.06};
  for (int i = 0; i < 500; ++i) a = soda::server::rating::update(a, b, i % 2);
  EXPECT_GE(a.deviation, 30);
  EXPECT_LE(a.deviation, 350);
}

TEST(Matchmaker, PicksTheMostUncertainIdleModelAndTheClosestOpponent) {
  using soda::server::ladder::candidate;
  std::vector<candidate> c = {
      {1, 1500, 100, false, 0, {}}, {2, 1600, 300, false, 0, {}}, {3, 1620, 80, false, 0, {}},
      {4, 1900, 50, false, 0, {}},  {5, 1601, 350, true, 0, {}},
  };
  auto m = soda::server::ladder::next_match(c);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->first, 2);   // 5 is less certain but busy
  EXPECT_EQ(m->second, 3);  // 20 points away
}

TEST(Matchmaker, AvoidsRepeats) {
  using soda::server::ladder::candidate;
  std::vector<candidate> c = {
      {1, 1500, 300, false, 0, {2, 2, 7}}, {2, 1510, 100, false, 0, {}}, {3, 1700, 100, false, 0, {}}};
  auto m = soda::server::ladder::next_match(c);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->second, 3);  // 200 points away beats 10 away plus two recent meetings (300)
}

TEST(Matchmaker, ARunawayLeaderDoesNotHogThePool) {
  using soda::server::ladder::candidate;
  // The leader's deviation stays highest, but it has played most of the recent matches.
  std::vector<candidate> c = {{1, 2400, 100, false, 9, {}}, {2, 1500, 85, false, 2, {}},
                              {3, 1450, 80, false, 1, {}}};
  EXPECT_EQ(soda::server::ladder::most_needed(c)->id, 3);
  c[0].recent_matches = 0;
  EXPECT_EQ(soda::server::ladder::most_needed(c)->id, 1);
}

TEST(Matchmaker, NeedsTwoIdleModels) {
  using soda::server::ladder::candidate;
  std::vector<candidate> c = {{1, 1500, 300, false, 0, {}}, {2, 1500, 300, true, 0, {}}};
  EXPECT_FALSE(soda::server::ladder::next_match(c));
  EXPECT_FALSE(soda::server::ladder::next_match({}));
}

TEST(Matchmaker, PlacementSpreadsOverTheLadder) {
  std::vector<std::int64_t> ladder(100);
  for (int i = 0; i < 100; ++i) ladder[static_cast<std::size_t>(i)] = i + 1;
  EXPECT_EQ(soda::server::ladder::placement_opponents(ladder, 5),
            (std::vector<std::int64_t>{11, 31, 51, 71, 91}));
  const std::vector<std::int64_t> two = {7, 9};
  EXPECT_EQ(soda::server::ladder::placement_opponents(two, 5), (std::vector<std::int64_t>{7, 9}));
  EXPECT_TRUE(soda::server::ladder::placement_opponents({}, 5).empty());
}

}  // namespace
