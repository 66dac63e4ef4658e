// The variation operators (common/include/soda/variation.hpp): seeded and
// deterministic, every child valid and round-tripping, failures reported.
#include <gtest/gtest.h>

#include <set>

#include "soda/model_xml.hpp"
#include "soda/variation.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

constexpr variation mutations[] = {
    variation::muscle_amplitude, variation::muscle_phase,  variation::rest_length, variation::world_wave,
    variation::add_mass,         variation::remove_mass,   variation::add_spring,  variation::remove_spring,
    variation::add_muscle,       variation::remove_muscle,
};

TEST(Rng, IsXoshiro256StarStarSeededBySplitmix) {
  // Pinned: a change of generator changes every evolved creature.
  rng a(1), b(1), c(2);
  const std::uint64_t first = a.next();
  EXPECT_EQ(first, b.next());
  EXPECT_NE(first, c.next());
  rng d(0);
  EXPECT_EQ(d.next(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, DrawsStayInRange) {
  rng r(7);
  std::set<std::size_t> seen;
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const std::size_t k = r.below(5);
    ASSERT_LT(k, 5u);
    seen.insert(k);
    const double n = r.normal();
    ASSERT_LE(std::abs(n), 6.0);
  }
  EXPECT_EQ(seen.size(), 5u);
}

TEST(Variation, NamesRoundTrip) {
  for (std::size_t i = 0; i < variation_count; ++i) {
    const auto v = static_cast<variation>(i);
    EXPECT_EQ(parse_variation(to_string(v)), v);
  }
  EXPECT_FALSE(parse_variation("teleport"));
}

// Every operator on every project model: the child is what the loader makes
// of its export (valid, within limits, exact round trip), and the same seed
// gives the same child.
TEST(Variation, EveryChildLoadsAndRoundTrips) {
  for (const auto& name : test::project_model_names()) {
    const model parent = test::project_model(name);
    for (const variation op : mutations) {
      for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        rng r1(seed), r2(seed);
        const auto a = mutate(parent, op, r1);
        const auto b = mutate(parent, op, r2);
        SCOPED_TRACE(name + " " + std::string(to_string(op)) + " seed " + std::to_string(seed));
        EXPECT_EQ(a.child, b.child);
        EXPECT_EQ(a.op, op);
        EXPECT_GE(a.attempts, 1);
        const auto back = load_model(export_model(a.child));
        ASSERT_TRUE(back) << back.error().to_string();
        model named = *back;
        named.name = a.child.name;
        EXPECT_EQ(named, a.child);
        if (!a.ok()) {
          EXPECT_EQ(a.child, parent) << a.failure;
        }
      }
    }
  }
}

TEST(Variation, EachOperatorDoesWhatItSays) {
  const model p = test::project_model("caterpillar");
  ASSERT_GT(p.muscles.size(), 0u);
  ASSERT_GT(p.springs.size(), 0u);
  auto run = [&](variation op) {
    rng r(11);
    auto out = mutate(p, op, r);
    EXPECT_TRUE(out.ok()) << to_string(op) << ": " << out.failure;
    return out.child;
  };
  EXPECT_EQ(run(variation::add_mass).masses.size(), p.masses.size() + 1);
  EXPECT_EQ(run(variation::add_mass).springs.size(), p.springs.size() + 2);
  EXPECT_EQ(run(variation::remove_mass).masses.size(), p.masses.size() - 1);
  EXPECT_EQ(run(variation::add_spring).springs.size(), p.springs.size() + 1);
  EXPECT_EQ(run(variation::remove_spring).springs.size(), p.springs.size() - 1);
  EXPECT_EQ(run(variation::add_muscle).muscles.size(), p.muscles.size() + 1);
  EXPECT_EQ(run(variation::remove_muscle).muscles.size(), p.muscles.size() - 1);
  const model amp = run(variation::muscle_amplitude);
  EXPECT_EQ(amp.masses, p.masses);
  EXPECT_NE(amp.muscles, p.muscles);
  EXPECT_NE(run(variation::muscle_phase).muscles, p.muscles);
  const model wave = run(variation::world_wave);
  EXPECT_NE(wave.wave_, p.wave_);
  EXPECT_EQ(wave.muscles, p.muscles);
  const model rest = run(variation::rest_length);
  EXPECT_TRUE(rest.springs != p.springs || rest.muscles != p.muscles);
}

TEST(Variation, DrawnOperatorsFollowTheWeights) {
  const model p = test::project_model("caterpillar");
  variation_settings only_add;
  std::fill(std::begin(only_add.weights), std::end(only_add.weights), 0.0);
  only_add.weights[static_cast<std::size_t>(variation::add_spring)] = 1;
  rng r(3);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(mutate(p, r, only_add).op, variation::add_spring);
}

TEST(Variation, AnEditPastTheLimitsIsRetriedThenReported) {
  const model p = test::project_model("caterpillar");
  variation_settings s;
  s.limits.max_masses = p.masses.size();  // no room for one more
  s.max_attempts = 5;
  rng r(5);
  const auto out = mutate(p, variation::add_mass, r, s);
  EXPECT_FALSE(out.ok());
  EXPECT_EQ(out.attempts, 5);
  EXPECT_EQ(out.child, p);
  EXPECT_NE(out.failure.find("add_mass found no valid child in 5 attempts"), std::string::npos) << out.failure;
  EXPECT_NE(out.failure.find("more than"), std::string::npos) << out.failure;
}

TEST(Variation, AnOperatorThatDoesNotApplySaysWhy) {
  model two = test::project_model("caterpillar");
  two.masses.resize(2);
  two.springs = {{1, 0, 1, 10}};
  two.muscles.clear();
  rng r(1);
  const auto out = mutate(two, variation::remove_mass, r);
  EXPECT_FALSE(out.ok());
  EXPECT_NE(out.failure.find("2 masses or fewer"), std::string::npos) << out.failure;
  EXPECT_FALSE(mutate(two, variation::muscle_phase, r).ok());
}

TEST(Crossover, JoinsAPartOfEachParentAcrossTheCut) {
  const model a = test::project_model("caterpillar");
  const model b = test::project_model("bulldozer");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    rng r1(seed), r2(seed);
    const auto c = crossover(a, b, r1);
    EXPECT_EQ(c.child, crossover(a, b, r2).child);
    ASSERT_TRUE(c.ok()) << c.failure;
    EXPECT_EQ(c.op, variation::crossover);
    EXPECT_GE(c.child.masses.size(), 2u);
    EXPECT_LT(c.child.masses.size(), a.masses.size() + b.masses.size());
    const auto back = load_model(export_model(c.child));
    ASSERT_TRUE(back) << back.error().to_string();
  }
}

}  // namespace
}  // namespace soda
