// Whole bouts: directions, determinism across runs and threads, and pinned
// trajectory hashes. A pinned hash changes only when the physics does: if a
// change is meant to alter trajectories, say so in its commit and re-pin.
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "soda/bout.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

bout_settings as_saved() {
  bout_settings s;
  s.left = direction::as_saved;
  s.right = direction::as_saved;
  return s;
}

TEST(Bout, RunsSecondsTimesFiftyPlusOneFrames) {
  SODA_REQUIRE_SHARED_MODELS();
  const model a = test::shared_model("daintywalker");
  bout_settings s = as_saved();
  s.seconds = 5;
  EXPECT_EQ(run_bout(a, a, s).frames, 251);
  s.seconds = 60;
  EXPECT_EQ(run_bout(a, a, s).frames, 3001);
}

TEST(Bout, NoContactScoresTheArenaPosition) {
  SODA_REQUIRE_SHARED_MODELS();
  // Both lines lie still far apart: no contact, the score is (L.right + R.left)/20.
  const model h = test::shared_model("horizontal_line");
  const bout_result r = run_bout(h, h, as_saved());
  EXPECT_FALSE(r.contact);
  EXPECT_EQ(r.score, static_cast<int>((r.left_bounds.max_x + r.right_bounds.min_x) / 20));
  EXPECT_EQ(r.result, winner::left);
}

TEST(Bout, AutoFlipsAModelThatWalksAwayFromItsOpponent) {
  SODA_REQUIRE_SHARED_MODELS();
  const model dainty = test::shared_model("daintywalker");
  const int walks = natural_direction(dainty);
  bout_settings s;  // auto on both sides
  const bout_result r = run_bout(dainty, dainty, s);
  EXPECT_EQ(r.left.flipped, walks < 0);
  EXPECT_EQ(r.right.flipped, walks > 0);
  s.left = direction::inverted;
  s.right = direction::as_saved;
  const bout_result forced = run_bout(dainty, dainty, s);
  EXPECT_TRUE(forced.left.flipped);
  EXPECT_FALSE(forced.right.flipped);
  // A known natural direction gives the same bout as computing it.
  bout_settings known;
  known.left_natural = walks;
  known.right_natural = walks;
  EXPECT_EQ(run_bout(dainty, dainty, known).trajectory_hash, r.trajectory_hash);
}

TEST(Bout, SameTrajectoryOnEveryRunAndThread) {
  SODA_REQUIRE_SHARED_MODELS();
  const model a = test::shared_model("climber");
  const model b = test::shared_model("monster_truck");
  const std::uint64_t first = run_bout(a, b, bout_settings{}).trajectory_hash;
  std::vector<std::future<std::uint64_t>> runs;
  for (int i = 0; i < 4; ++i)
    runs.push_back(std::async(std::launch::async, [&] { return run_bout(a, b, bout_settings{}).trajectory_hash; }));
  for (auto& f : runs) EXPECT_EQ(f.get(), first);
}

struct pinned {
  const char* left;
  const char* right;
  direction left_dir, right_dir;
  std::uint64_t hash;
  int score;
  ruleset rules = ruleset::classic;
};

class PinnedBouts : public testing::TestWithParam<vector_kernels> {};

// The same hashes from every kernel path, so a machine with AVX-512F also
// checks the SSE2 code that CPUs without it run.
TEST_P(PinnedBouts, GiveTheirPinnedTrajectoryHashes) {
  SODA_REQUIRE_SHARED_MODELS();
  const test::scoped_vector_kernels kernels(GetParam());
  if (GetParam() == vector_kernels::baseline) {
    EXPECT_NE(vector_kernels_in_use(), "avx512f");
  }
  const pinned table[] = {
      {"daintywalker", "carefulslug", direction::as_saved, direction::as_saved, 0x8b2081da73cb8f2d, 277},
      {"climber", "monster_truck", direction::as_saved, direction::as_saved, 0xeba1b699033e2dc2, -87},
      {"car", "treader", direction::as_saved, direction::as_saved, 0x207eec1447435bf6, -52},
      {"roller", "climber", direction::automatic, direction::automatic, 0x07fe2380f2009055, 34},
      {"wheel", "wheel", direction::automatic, direction::automatic, 0xb2e20df3eea5bfce, 40},
      {"vertical_line", "ramp", direction::inverted, direction::as_saved, 0x4b80bbc804245b46, -8},
      {"roller", "climber", direction::automatic, direction::automatic, 0x2e43642709ce945a, -17, ruleset::arena},
      {"car", "treader", direction::as_saved, direction::as_saved, 0x5b2b3a9bbed0b311, -93, ruleset::arena},
      {"daintywalker", "daintywalker", direction::automatic, direction::mirrored, 0x00e74b5036eaf323, 0, ruleset::arena},
  };
  for (const auto& p : table) {
    bout_settings s;
    s.rules = p.rules;
    s.left = p.left_dir;
    s.right = p.right_dir;
    const bout_result r = run_bout(test::shared_model(p.left), test::shared_model(p.right), s);
    EXPECT_EQ(r.trajectory_hash, p.hash) << p.left << " vs " << p.right << " (" << vector_kernels_in_use()
                                         << "): 0x" << std::hex << r.trajectory_hash << std::dec << ", score "
                                         << r.score;
    EXPECT_EQ(r.score, p.score) << p.left << " vs " << p.right;
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, PinnedBouts, testing::Values(vector_kernels::widest, vector_kernels::baseline),
                         [](const testing::TestParamInfo<vector_kernels>& kernels) {
                           return kernels.param == vector_kernels::widest ? "Widest" : "Baseline";
                         });

}  // namespace
}  // namespace soda
