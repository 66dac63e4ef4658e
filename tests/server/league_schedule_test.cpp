// The pure parts of leagues: the circle method's fixtures, the standings and
// their tie-breaks, and the UTC times the API takes.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "leagues/round_robin.hpp"
#include "leagues/standings.hpp"
#include "utc_time.hpp"

namespace {

using namespace soda::server::leagues;
using soda::server::format_utc;
using soda::server::parse_utc;

TEST(LeagueSchedule, EveryOrderedPairOnceNobodyTwiceInARound) {
  for (int n = 2; n <= 8; ++n) {
    SCOPED_TRACE("entrants " + std::to_string(n));
    const auto rounds = double_round_robin(n);
    const int padded = n + n % 2;
    ASSERT_EQ(static_cast<int>(rounds.size()), 2 * (padded - 1));
    std::set<std::pair<int, int>> seen;
    std::map<int, int> lefts;
    for (const auto& games : rounds) {
      std::set<int> playing;
      for (const auto& p : games) {
        ASSERT_NE(p.left, p.right);
        ASSERT_GE(p.left, 0);
        ASSERT_LT(p.right, n);
        EXPECT_TRUE(playing.insert(p.left).second);
        EXPECT_TRUE(playing.insert(p.right).second);
        EXPECT_TRUE(seen.insert({p.left, p.right}).second) << p.left << " v " << p.right;
        ++lefts[p.left];
      }
      // Everyone plays each round except the one drawn against the bye.
      EXPECT_EQ(static_cast<int>(playing.size()), n - n % 2);
    }
    EXPECT_EQ(static_cast<int>(seen.size()), n * (n - 1));
    for (int i = 0; i < n; ++i) EXPECT_EQ(lefts[i], n - 1) << "entrant " << i;
    // The second half is the first with the sides swapped.
    const auto half = rounds.size() / 2;
    for (std::size_t r = 0; r < half; ++r) {
      ASSERT_EQ(rounds[r].size(), rounds[r + half].size());
      for (std::size_t i = 0; i < rounds[r].size(); ++i) {
        EXPECT_EQ(rounds[r][i].left, rounds[r + half][i].right);
        EXPECT_EQ(rounds[r][i].right, rounds[r + half][i].left);
      }
    }
  }
  EXPECT_TRUE(double_round_robin(1).empty());
  EXPECT_TRUE(double_round_robin(0).empty());
}

std::vector<std::int64_t> order(const std::vector<standing>& table) {
  std::vector<std::int64_t> out;
  for (const auto& s : table) out.push_back(s.model);
  return out;
}

bout_result win(std::int64_t winner, std::int64_t loser, int by = 10) {
  return {winner, loser, by, soda::winner::left};
}

TEST(LeagueStandings, PointsAreThreeForAWinOneForADraw) {
  const auto t = compute_standings({1, 2, 3}, {win(1, 2), {2, 3, 0, soda::winner::draw}, {3, 1, -5, soda::winner::right}});
  ASSERT_EQ(t.size(), 3u);
  // 2 and 3 tie on everything but the score difference: -10 against -5.
  EXPECT_EQ(order(t), (std::vector<std::int64_t>{1, 3, 2}));
  EXPECT_EQ(t[0].points, 6);
  EXPECT_EQ(t[0].wins, 2);
  EXPECT_EQ(t[0].score_difference, 15);
  EXPECT_EQ(t[1].points, 1);
  EXPECT_EQ(t[1].draws, 1);
  EXPECT_EQ(t[1].losses, 1);
  EXPECT_EQ(t[1].played, 2);
  EXPECT_EQ(t[1].score_difference, -5);
  EXPECT_EQ(t[2].points, 1);
  EXPECT_EQ(t[2].score_difference, -10);
}

TEST(LeagueStandings, HeadToHeadBeatsSonnebornBergerAndId) {
  // 1 and 2 have 3 points each; 1's win was against the strong 3 (more
  // Sonneborn-Berger), but 2 beat 1.
  const auto t = compute_standings({1, 2, 3, 4},
                                   {win(2, 1), win(1, 3), win(3, 4), {4, 3, -10, soda::winner::right}});
  EXPECT_EQ(order(t), (std::vector<std::int64_t>{3, 2, 1, 4}));
  EXPECT_EQ(t[1].points, t[2].points);
  EXPECT_EQ(t[1].head_to_head, 3);
  EXPECT_EQ(t[2].head_to_head, 0);
  EXPECT_DOUBLE_EQ(t[1].sonneborn_berger, 3);
  EXPECT_DOUBLE_EQ(t[2].sonneborn_berger, 6);
}

TEST(LeagueStandings, SonnebornBergerBeatsScoreDifference) {
  // 1 and 2 draw each other (equal head-to-head) and have 4 points each; 2
  // beat 3 (6 points), 1 beat 4 (0 points) by far more.
  const auto t = compute_standings(
      {1, 2, 3, 4}, {{1, 2, 0, soda::winner::draw}, win(2, 3, 1), win(1, 4, 50), win(3, 4), {4, 3, -10, soda::winner::right}});
  EXPECT_EQ(order(t), (std::vector<std::int64_t>{3, 2, 1, 4}));
  EXPECT_EQ(t[1].points, t[2].points);
  EXPECT_EQ(t[1].head_to_head, t[2].head_to_head);
  EXPECT_DOUBLE_EQ(t[1].sonneborn_berger, 6 + 4 / 2.0);
  EXPECT_DOUBLE_EQ(t[2].sonneborn_berger, 0 + 4 / 2.0);
  EXPECT_LT(t[1].score_difference, t[2].score_difference);
}

TEST(LeagueStandings, ScoreDifferenceThenLowerId) {
  // Each wins once against the other: equal points, head-to-head and
  // Sonneborn-Berger; 2 won by more.
  const auto t = compute_standings({1, 2}, {win(1, 2, 10), win(2, 1, 30)});
  EXPECT_EQ(order(t), (std::vector<std::int64_t>{2, 1}));
  EXPECT_EQ(t[0].score_difference, 20);
  EXPECT_EQ(t[1].score_difference, -20);
  // Nothing tells them apart: the lower id first.
  const auto d = compute_standings({7, 3}, {{7, 3, 0, soda::winner::draw}, {3, 7, 0, soda::winner::draw}});
  EXPECT_EQ(order(d), (std::vector<std::int64_t>{3, 7}));
  // Entrants without a result still have a row; strangers are ignored.
  const auto e = compute_standings({5, 6}, {win(8, 9)});
  EXPECT_EQ(order(e), (std::vector<std::int64_t>{5, 6}));
  EXPECT_EQ(e[0].played, 0);
}

TEST(LeagueTime, ParsesIso8601UtcAndFormatsTheStoredForm) {
  const auto t = parse_utc("2026-12-13T15:04:05Z");
  ASSERT_TRUE(t);
  EXPECT_EQ(format_utc(*t), "2026-12-13T15:04:05.000Z");
  EXPECT_EQ(format_utc(*parse_utc("2024-02-29T23:59:59.1234+00:00")), "2024-02-29T23:59:59.123Z");
  EXPECT_EQ(format_utc(*parse_utc("1970-01-01T00:00:00.5Z")), "1970-01-01T00:00:00.500Z");
  for (const char* bad : {"", "2026-12-13", "2026-12-13T15:04:05", "2026-12-13 15:04:05Z",
                          "2026-02-30T00:00:00Z", "2026-12-13T24:00:00Z", "2026-12-13T15:04:05+01:00",
                          "2026-12-13T15:04:05.Z", "2026-12-13T15:04:05Zjunk"}) {
    EXPECT_FALSE(parse_utc(bad)) << bad;
  }
}

}  // namespace
