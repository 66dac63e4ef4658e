// link_forces (eight or two links per step, chosen at run time) against the plain
// 2008 loop of apply_spring_force, bit for bit, on bodies made to hit its
// edge cases: links at rest, coincident ends, masses with no links or many,
// link counts that leave tails for the two-lane and scalar code, and a NaN
// position.
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "soda/classic/link_forces.hpp"
#include "soda/classic/muscle_length.hpp"
#include "soda/classic/spring_force.hpp"
#include "test_support.hpp"

namespace soda::classic {
namespace {

body random_body(std::uint32_t seed, std::size_t masses, std::size_t springs, std::size_t muscles) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-60.0, 60.0), unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, masses - 1);
  body b;
  for (std::size_t i = 0; i < masses; ++i) {
    // Every seventh mass on top of the one before: links with coincident ends.
    const bool twin = i > 0 && i % 7 == 0;
    b.x.push_back(twin ? b.x.back() : coordinate(rng));
    b.y.push_back(twin ? b.y.back() : coordinate(rng));
  }
  b.ax.assign(masses, 0.0);
  b.ay.assign(masses, 0.0);
  b.k = 0.1 + unit(rng);
  b.wave_amplitude = unit(rng);
  b.wave_phase = unit(rng);
  b.wave_speed = 0.01 * unit(rng);
  b.counter = 37;
  const auto make_link = [&](bool muscle, std::size_t n) {
    link s;
    // Mass 0 is in every tenth link, so one sum is long.
    s.a = static_cast<int>(n % 10 == 0 ? 0 : pick(rng));
    do s.b = static_cast<int>(pick(rng));
    while (s.b == s.a);
    const double dx = b.x[s.b] - b.x[s.a], dy = b.y[s.b] - b.y[s.a];
    // Every fifth spring exactly at rest.
    s.rest_length = !muscle && n % 5 == 0 ? std::sqrt(dx * dx + dy * dy) : 100.0 * unit(rng);
    if (muscle) {
      s.amplitude = unit(rng);
      s.phase = unit(rng);
      s.sin_phase = std::sin(2 * std::numbers::pi * s.phase);
      s.cos_phase = std::cos(2 * std::numbers::pi * s.phase);
    }
    return s;
  };
  for (std::size_t i = 0; i < springs; ++i) b.springs.push_back(make_link(false, i));
  for (std::size_t i = 0; i < muscles; ++i) b.muscles.push_back(make_link(true, i));
  return b;
}

// The 2008 order, one link at a time.
void reference_forces(body& b, bool springs_first) {
  b.ax.assign(b.size(), 0.0);
  b.ay.assign(b.size(), 0.0);
  const wave_angle w = wave_at(b);
  const auto springs = [&] {
    for (const link& s : b.springs) apply_spring_force(b, s, s.rest_length);
  };
  const auto muscles = [&] {
    for (const link& m : b.muscles) apply_spring_force(b, m, muscle_length(b, m, w));
  };
  if (springs_first) {
    springs();
    muscles();
  } else {
    muscles();
    springs();
  }
}

void expect_same_bits(const std::vector<double>& want, const std::vector<double>& got, const char* what) {
  ASSERT_EQ(want.size(), got.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(want[i]), std::bit_cast<std::uint64_t>(got[i]))
        << what << "[" << i << "]: " << want[i] << " against " << got[i];
}

struct shape {
  std::size_t masses, springs, muscles;
};

class LinkForces : public testing::TestWithParam<vector_kernels> {};

TEST_P(LinkForces, SumLikeThe2008LoopBitForBit) {
  const test::scoped_vector_kernels kernels(GetParam());
  const shape shapes[] = {{2, 1, 0}, {3, 2, 1}, {13, 17, 9}, {37, 101, 29}, {88, 200, 48}, {5, 0, 7}};
  std::uint32_t seed = 1;
  for (const shape& sh : shapes)
    for (int nan_mass = -1; nan_mass < 1; ++nan_mass, ++seed)
      for (const bool springs_first : {true, false}) {
        body b = random_body(seed, sh.masses, sh.springs, sh.muscles);
        if (nan_mass >= 0) b.x[static_cast<std::size_t>(nan_mass)] = std::nan("");
        body want = b;
        reference_forces(want, springs_first);
        link_forces forces(b);
        forces.apply(b, springs_first);
        // Twice: the second frame reuses the buffers of the first.
        forces.apply(b, springs_first);
        SCOPED_TRACE(testing::Message() << sh.masses << " masses, " << sh.springs << " springs, " << sh.muscles
                                        << " muscles, NaN " << (nan_mass >= 0) << ", springs first "
                                        << springs_first << ", " << vector_kernels_in_use());
        expect_same_bits(want.ax, b.ax, "ax");
        expect_same_bits(want.ay, b.ay, "ay");
      }
}

INSTANTIATE_TEST_SUITE_P(Kernels, LinkForces, testing::Values(vector_kernels::widest, vector_kernels::baseline),
                         [](const testing::TestParamInfo<vector_kernels>& kernels) {
                           return kernels.param == vector_kernels::widest ? "Widest" : "Baseline";
                         });

}  // namespace
}  // namespace soda::classic
