// The arena rule set: side-fair and tunnel-free by construction, checked on
// real and project models; classic model physics where nothing touches.
#include <cmath>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "soda/arena/contact_solver.hpp"
#include "soda/arena/simulation.hpp"
#include "soda/bout.hpp"
#include "soda/classic/simulation.hpp"
#include "soda/crossing.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

// Records every frame's positions.
struct trajectory : frame_sink {
  std::vector<std::vector<double>> lx, ly, rx, ry;
  void frame(const frame_view& v) override {
    lx.emplace_back(v.left.x.begin(), v.left.x.end());
    ly.emplace_back(v.left.y.begin(), v.left.y.end());
    rx.emplace_back(v.right.x.begin(), v.right.x.end());
    ry.emplace_back(v.right.y.begin(), v.right.y.end());
  }
};

bout_settings arena_settings() {
  bout_settings s;
  s.rules = ruleset::arena;
  return s;
}

// Exact mirror images: x_left[i] == -x_right[i] and y equal, bit for bit.
::testing::AssertionResult mirror_images(const trajectory& t) {
  for (std::size_t f = 0; f < t.lx.size(); ++f)
    for (std::size_t i = 0; i < t.lx[f].size(); ++i)
      if (t.lx[f][i] != -t.rx[f][i] || t.ly[f][i] != t.ry[f][i])
        return ::testing::AssertionFailure() << "frame " << f + 1 << " mass " << i << ": " << t.lx[f][i]
                                             << "," << t.ly[f][i] << " vs " << t.rx[f][i] << "," << t.ry[f][i];
  return ::testing::AssertionSuccess();
}

void expect_fair_self_bout(const model& m) {
  trajectory t;
  const bout_result r = run_bout(m, m, arena_settings(), &t);
  EXPECT_EQ(r.score, 0) << m.name;
  EXPECT_EQ(r.tunnelled, 0) << m.name;
  EXPECT_TRUE(mirror_images(t)) << m.name;
}

TEST(Arena, EveryRealModelAgainstItselfIsAnExactMirrorAndADraw) {
  SODA_REQUIRE_SHARED_MODELS();
  for (const auto& n : test::shared_model_names()) expect_fair_self_bout(test::shared_model(n));
}

TEST(Arena, EveryProjectModelAgainstItselfIsAnExactMirrorAndADraw) {
  const auto names = test::project_model_names();
  ASSERT_FALSE(names.empty());
  for (const auto& n : names) expect_fair_self_bout(test::project_model(n));
}

TEST(Arena, SwappingSidesMirrorsTheBoutAndNegatesTheScore) {
  SODA_REQUIRE_SHARED_MODELS();
  const std::pair<const char*, const char*> pairs[] = {
      {"daintywalker", "carefulslug"}, {"roller", "climber"}, {"car", "treader"}, {"wheel", "robot"}};
  for (const auto& [a, b] : pairs) {
    const model ma = test::shared_model(a), mb = test::shared_model(b);
    trajectory ab, ba;
    const bout_result r1 = run_bout(ma, mb, arena_settings(), &ab);
    const bout_result r2 = run_bout(mb, ma, arena_settings(), &ba);
    EXPECT_EQ(r1.score, -r2.score) << a << " vs " << b;
    ASSERT_EQ(ab.lx.size(), ba.lx.size());
    bool mirrored = true;
    for (std::size_t f = 0; f < ab.lx.size() && mirrored; ++f)
      for (std::size_t i = 0; i < ab.lx[f].size() && mirrored; ++i)
        mirrored = ab.lx[f][i] == -ba.rx[f][i] && ab.ly[f][i] == ba.ry[f][i];
    EXPECT_TRUE(mirrored) << a << " vs " << b;
  }
}

// Without contact the arena moves models exactly as classic does, up to
// rounding (its coordinates are centred and both models sum springs first).
TEST(Arena, WithoutContactTrajectoriesAgreeWithClassic) {
  SODA_REQUIRE_SHARED_MODELS();
  for (const auto& n : test::shared_model_names()) {
    const model m = test::shared_model(n);
    classic::simulation c(m, nullptr, 850, false, false, false);
    arena::simulation a(m, nullptr, {}, {});
    const int frames = n == "wheel" ? 100 : 3000;
    double worst = 0;
    while (c.frame() < frames) {
      c.step();
      a.step();
      for (std::size_t i = 0; i < m.masses.size(); ++i) {
        const double want_x = c.left().x[i], want_y = c.left().y[i];
        const double got_x = a.left().x[i] + 425.0, got_y = a.left().y[i];
        worst = std::max({worst, std::abs(got_x - want_x) / std::max(1.0, std::abs(want_x)),
                          std::abs(got_y - want_y) / std::max(1.0, std::abs(want_y))});
      }
    }
    EXPECT_LT(worst, 1e-9) << n;
  }
}

// One mass hitting a spring square on: momentum among the three masses is
// kept, the mass bounces with the restitution, the spring takes the push.
TEST(Arena, ResponseConservesMomentum) {
  classic::body masses, links;
  auto init = [](classic::body& b, std::vector<double> x, std::vector<double> y, std::vector<double> vx,
                 std::vector<double> vy) {
    b.x = x, b.y = y, b.vx = vx, b.vy = vy;
    b.old_x = x, b.old_y = y, b.old_vx = vx, b.old_vy = vy;
    b.ax.assign(x.size(), 0), b.ay.assign(x.size(), 0);
  };
  // The spring lies along x from (0,10) to (10,10); the mass comes down through it at x = 3.
  init(masses, {3}, {9}, {0.5}, {-2});
  masses.old_x = {2.5};
  masses.old_y = {11};
  init(links, {0, 10}, {10, 10}, {0, 0}, {0.25, 0.25});
  links.old_y = {9.75, 9.75};
  links.springs = {{0, 1, 10.0, 0, 0}};
  std::vector<arena::contact_point> lc = {{0, 0, 0.5, 0.3, 1}}, rc;
  const double px = masses.vx[0] + links.vx[0] + links.vx[1];
  const double py = masses.vy[0] + links.vy[0] + links.vy[1];
  arena::contact_solver solver;
  solver.solve_velocities(masses, links, lc, rc);
  EXPECT_NEAR(masses.vx[0] + links.vx[0] + links.vx[1], px, 1e-12);
  EXPECT_NEAR(masses.vy[0] + links.vy[0] + links.vy[1], py, 1e-12);
  const double vn = masses.vy[0] - (0.7 * links.vy[0] + 0.3 * links.vy[1]);
  EXPECT_NEAR(vn, 0.2 * 2.25, 1e-12);  // approached at 2.25, leaves at restitution 0.2
  EXPECT_LT(links.vy[0], 0.25);          // the spring was pushed down
  solver.solve_positions(masses, links, lc, rc);
  EXPECT_GT(masses.y[0], links.y[0] + 0.3 * (links.y[1] - links.y[0]));  // back above the spring
}

// No mass ends a frame through an opposing spring, in any of the 196 ordered
// pairs of real models (60 s, auto). One test per left model for ctest.
class ArenaTunnelling : public testing::TestWithParam<std::string> {};

TEST_P(ArenaTunnelling, NoMassEndsAFrameThroughAnOpposingSpring) {
  SODA_REQUIRE_SHARED_MODELS();
  const model l = test::shared_model(GetParam());
  int classic_tunnelled = 0;
  for (const auto& n : test::shared_model_names()) {
    const model r = test::shared_model(n);
    const bout_result a = run_bout(l, r, arena_settings());
    EXPECT_EQ(a.tunnelled, 0) << l.name << " vs " << r.name;
    classic_tunnelled += run_bout(l, r, bout_settings{}).tunnelled;
  }
  std::cout << "  " << l.name << " on the left: classic tunnelled " << classic_tunnelled << " times, arena 0\n";
}

INSTANTIATE_TEST_SUITE_P(RealModels, ArenaTunnelling,
                         testing::Values("KeniF_triangle", "beast", "car", "carefulslug", "climber",
                                         "daintywalker", "horizontal_line", "monster_truck", "ramp",
                                         "robot", "roller", "treader", "vertical_line", "wheel"),
                         [](const auto& p) { return p.param; });

// An independent recount of tunnelling: every mass against every opposing
// link, from each frame's start positions to its end positions, with no broad
// phase and none of the engine's bookkeeping.
struct crossing_counter : frame_sink {
  const model* left;
  const model* right;
  std::vector<double> lx, ly, rx, ry;  // the previous frame
  int crossings = 0;
  void begin(const bout_setup& s) override {
    left = s.left, right = s.right;
    lx.assign(s.left_start.x.begin(), s.left_start.x.end());
    ly.assign(s.left_start.y.begin(), s.left_start.y.end());
    rx.assign(s.right_start.x.begin(), s.right_start.x.end());
    ry.assign(s.right_start.y.begin(), s.right_start.y.end());
  }
  static int count(const model& mm, const std::vector<double>& mx0, const std::vector<double>& my0, body_view m1,
                   const model& lm, const std::vector<double>& lx0, const std::vector<double>& ly0, body_view l1) {
    int n = 0;
    auto ends = [&](int a, int b, std::size_t i) {
      const moving_point p{{mx0[i], my0[i]}, {m1.x[i], m1.y[i]}};
      const moving_point pa{{lx0[a], ly0[a]}, {l1.x[a], l1.y[a]}};
      const moving_point pb{{lx0[b], ly0[b]}, {l1.x[b], l1.y[b]}};
      return find_crossing(p, pa, pb).has_value();
    };
    for (std::size_t i = 0; i < mm.masses.size(); ++i) {
      for (const auto& s : lm.springs) n += ends(s.a, s.b, i);
      for (const auto& s : lm.muscles) n += ends(s.a, s.b, i);
    }
    return n;
  }
  void frame(const frame_view& v) override {
    crossings += count(*left, lx, ly, v.left, *right, rx, ry, v.right) +
                 count(*right, rx, ry, v.right, *left, lx, ly, v.left);
    lx.assign(v.left.x.begin(), v.left.x.end());
    ly.assign(v.left.y.begin(), v.left.y.end());
    rx.assign(v.right.x.begin(), v.right.x.end());
    ry.assign(v.right.y.begin(), v.right.y.end());
  }
};

TEST(Arena, AnIndependentRecountFindsNoTunnelling) {
  SODA_REQUIRE_SHARED_MODELS();
  const std::pair<const char*, const char*> pairs[] = {
      {"daintywalker", "carefulslug"}, {"roller", "climber"}, {"wheel", "wheel"}, {"beast", "robot"}};
  for (const auto& [a, b] : pairs) {
    crossing_counter arena_count, classic_count;
    run_bout(test::shared_model(a), test::shared_model(b), arena_settings(), &arena_count);
    const bout_result c = run_bout(test::shared_model(a), test::shared_model(b), bout_settings{}, &classic_count);
    EXPECT_EQ(arena_count.crossings, 0) << a << " vs " << b;
    // The engine's own classic count agrees with the recount: the count is real.
    EXPECT_EQ(classic_count.crossings, c.tunnelled) << a << " vs " << b;
    std::cout << "  " << a << " vs " << b << ": classic " << classic_count.crossings << ", arena "
              << arena_count.crossings << "\n";
  }
}

// The dissertation's league under arena rules still has a hierarchy: climber
// on top, daintywalker at the bottom, roller above daintywalker. Those hold
// under small perturbations of the rules (a 1% change of the slop, measured);
// carefulslug's total does not (it swings between about -300 and +200), so its
// place against roller is reported, not asserted.
TEST(Arena, LeagueStillHasAHierarchy) {
  SODA_REQUIRE_SHARED_MODELS();
  const char* names[] = {"daintywalker", "carefulslug", "climber", "monster_truck", "roller"};
  std::map<std::string, int> total;
  for (const char* a : names)
    for (const char* b : names) {
      if (std::string(a) == b) continue;
      const bout_result r = run_bout(test::shared_model(a), test::shared_model(b), arena_settings());
      total[a] += r.score;
      total[b] -= r.score;
    }
  for (const auto& [n, t] : total) std::cout << "  " << n << " " << t << "\n";
  for (const char* n : {"carefulslug", "daintywalker", "monster_truck", "roller"})
    EXPECT_GT(total["climber"], total[n]) << n;
  for (const char* n : {"carefulslug", "climber", "monster_truck", "roller"})
    EXPECT_LT(total["daintywalker"], total[n]) << n;
}

}  // namespace
}  // namespace soda
