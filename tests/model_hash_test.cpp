// canonical_hash: the same creature gives the same hash whatever its ids,
// element order, whitespace, name or a shift in x; a different creature a
// different one.
#include <set>

#include <gtest/gtest.h>

#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

model three_masses() {
  model m;
  m.friction = 0.05;
  m.gravity = 0.3;
  m.springyness = 0.2;
  m.wave_ = {0.5, 0.1, 0.01, "forward"};
  m.masses = {{1, 0.1, 0, 0, 0}, {2, 50.3, 0, 0.5, 0}, {3, 25.7, 40.2, 0, 0}};
  m.springs = {{1, 0, 1, 50.2}, {2, 1, 2, 47.1}};
  m.muscles = {{1, 2, 0, 47.0, 0.5, 0.25}};
  return m;
}

TEST(ModelHash, IgnoresIdsOrderNamesAndEndOrder) {
  const model m = three_masses();
  model other = m;
  other.name = "renamed";
  other.comment = "a comment";
  // Renumber and reorder the masses: Mass#7 (was #3), #8 (was #1), #9 (was #2).
  other.masses = {{7, 25.7, 40.2, 0, 0}, {8, 0.1, 0, 0, 0}, {9, 50.3, 0, 0.5, 0}};
  other.springs = {{5, 2, 0, 47.1}, {6, 2, 1, 50.2}};  // reordered, ends swapped
  other.muscles = {{4, 1, 0, 47.0, 0.5, 0.25}};
  EXPECT_EQ(canonical_hash(other), canonical_hash(m));
}

TEST(ModelHash, IgnoresAShiftInX) {
  const model m = three_masses();
  for (const double shift : {100.0, -3.7, 1234.567}) {
    model shifted = m;
    for (auto& p : shifted.masses) p.x += shift;
    EXPECT_EQ(canonical_hash(shifted), canonical_hash(m)) << shift;
  }
}

TEST(ModelHash, SeesEveryPhysicalChange) {
  const model m = three_masses();
  const std::string h = canonical_hash(m);
  auto differs = [&](auto change) {
    model c = m;
    change(c);
    return canonical_hash(c) != h;
  };
  EXPECT_TRUE(differs([](model& c) { c.masses[2].y += 1; }));
  EXPECT_TRUE(differs([](model& c) { c.masses[2].x += 0.01; }));
  EXPECT_TRUE(differs([](model& c) { c.masses[1].vx = 0; }));
  EXPECT_TRUE(differs([](model& c) { c.springs[0].rest_length = 51; }));
  EXPECT_TRUE(differs([](model& c) { c.springs[1].b = 0; }));
  EXPECT_TRUE(differs([](model& c) { c.muscles[0].phase = 0.3; }));
  EXPECT_TRUE(differs([](model& c) { c.friction = 0.04; }));
  EXPECT_TRUE(differs([](model& c) { c.wave_.speed = 0.02; }));
  EXPECT_TRUE(differs([](model& c) {  // a spring turned into a muscle
    c.muscles.push_back({2, c.springs[0].a, c.springs[0].b, c.springs[0].rest_length, 0, 0});
    c.springs.erase(c.springs.begin());
  }));
}

TEST(ModelHash, SameForReformattedFiles) {
  SODA_REQUIRE_SHARED_MODELS();
  std::set<std::string> seen;
  for (const auto& name : test::shared_model_names()) {
    const auto text = test::read_file(test::shared_models_dir() / (name + ".xml"));
    const model m = *load_model(text);
    const model reformatted = *load_model(export_model(m));  // other whitespace and layout
    EXPECT_EQ(canonical_hash(reformatted), canonical_hash(m)) << name;
    seen.insert(canonical_hash(m));
  }
  // horizontal_line and vertical_line are different creatures; all 14 differ.
  EXPECT_EQ(seen.size(), test::shared_model_names().size());
}

}  // namespace
}  // namespace soda
