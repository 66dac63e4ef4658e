// The dissertation's league (seed section 6.2.2): five models, ten pairings,
// each model on both sides, 60 s, classic rules, directions `auto`. The 2008
// engine's table is the reference; a faithful port must agree on the winner of
// at least 16 of the 20 bouts and on the accumulated order.
#include <algorithm>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "soda/bout.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

struct league_row {
  const char* m1;
  const char* m2;
  int m1_left;   // m1's score when it plays on the left
  int m1_right;  // m1's score when it plays on the right
};

// Seed, table of section 6.2.2.
constexpr league_row dissertation_league[] = {
    {"daintywalker", "carefulslug", 18, 4},  {"climber", "daintywalker", 51, 70},
    {"climber", "monster_truck", 19, 10},    {"climber", "roller", 2, -33},
    {"climber", "carefulslug", 35, 32},      {"daintywalker", "monster_truck", -43, -67},
    {"daintywalker", "roller", -41, -34},    {"carefulslug", "monster_truck", 6, -36},
    {"carefulslug", "roller", -37, -57},     {"monster_truck", "roller", 1, -23},
};

int sign(int v) { return (v > 0) - (v < 0); }

TEST(DissertationLeague, SameWinnersAndOrderAsThe2008Engine) {
  SODA_REQUIRE_SHARED_MODELS();
  std::map<std::string, model> models;
  std::map<std::string, int> natural;
  for (const char* n : {"daintywalker", "carefulslug", "climber", "monster_truck", "roller"}) {
    models[n] = test::shared_model(n);
    natural[n] = natural_direction(models[n]);
  }
  std::map<std::string, int> total;
  int same_winner = 0;
  for (const auto& row : dissertation_league) {
    for (const bool m1_left : {true, false}) {
      const std::string l = m1_left ? row.m1 : row.m2, r = m1_left ? row.m2 : row.m1;
      bout_settings s;
      s.left_natural = natural[l];
      s.right_natural = natural[r];
      const bout_result res = run_bout(models[l], models[r], s);
      const int m1_score = m1_left ? res.score : -res.score;
      const int want = m1_left ? row.m1_left : row.m1_right;
      same_winner += sign(m1_score) == sign(want);
      total[row.m1] += m1_score;
      total[row.m2] -= m1_score;
      std::cout << "  " << l << " vs " << r << ": " << res.score << " (2008 engine: "
                << (m1_left ? want : -want) << ")\n";
    }
  }
  std::vector<std::pair<int, std::string>> order;
  for (const auto& [n, t] : total) order.push_back({-t, n});
  std::sort(order.begin(), order.end());
  std::vector<std::string> names;
  for (const auto& [t, n] : order) {
    names.push_back(n);
    std::cout << "  " << n << " " << -t << "\n";
  }
  EXPECT_GE(same_winner, 16) << "of 20 bouts";
  EXPECT_EQ(names, (std::vector<std::string>{"roller", "climber", "monster_truck", "carefulslug",
                                             "daintywalker"}));
  std::cout << "  same winner in " << same_winner << " of 20\n";
}

}  // namespace
}  // namespace soda
