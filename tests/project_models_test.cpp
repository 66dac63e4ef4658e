// The project's own creatures (models/, written by scripts/make_models.py):
// they load, round-trip through export, start standing on the ground at rest,
// stay finite and on the stage when run alone, and the walkers and rollers
// that models/README.md says travel do travel, both ways (as saved and with
// "Invert Direction", which is how a bout makes a model face its opponent).
// These tests need nothing from ../shared.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "soda/bout.hpp"
#include "soda/classic/simulation.hpp"
#include "soda/model_xml.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

constexpr double arena_width = 850;
constexpr double min_travel = 50;  // px of centroid travel in a 60 s solo run

// The walkers and rollers of models/README.md and the way each walks as saved.
struct traveller {
  const char* name;
  int direction;  // +1 right, -1 left
};
constexpr traveller travellers[] = {
    {"belly_bumper", +1},  {"big_wheel", +1},     {"box_trotter", -1},   {"bulldozer", -1},
    {"caterpillar", +1},   {"crab_scuttler", -1}, {"hoop_roller", +1},   {"inchworm", +1},
    {"jelly_blob", +1},    {"pocket_tripod", +1}, {"stilt_strider", +1}, {"tumbling_cube", +1},
};

double centroid_x(const classic::body& b) {
  double sum = 0;
  for (const double x : b.x) sum += x;
  return sum / static_cast<double>(b.size());
}

// Centroid travel over a 60 s bout's worth of frames, alone on the stage.
double solo_travel(const model& m, bool inverted) {
  classic::simulation sim(m, nullptr, arena_width, inverted, false, false);
  const double start = centroid_x(sim.left());
  while (sim.frame() < frames_for(60)) sim.step();
  return centroid_x(sim.left()) - start;
}

std::vector<std::string> names() { return test::project_model_names(); }

TEST(ProjectModels, ThereAreAtLeastEight) {
  const auto all = names();
  EXPECT_GE(all.size(), 8u) << "models/ is " << test::project_models_dir();
  for (const traveller& t : travellers)
    EXPECT_TRUE(std::find(all.begin(), all.end(), t.name) != all.end()) << t.name << " is missing";
}

TEST(ProjectModels, EveryOneLoadsWithANameAndAComment) {
  for (const std::string& n : names()) {
    SCOPED_TRACE(n);
    const auto m = load_model(test::read_file(test::project_models_dir() / (n + ".xml")));
    ASSERT_TRUE(m) << m.error().to_string();
    EXPECT_FALSE(m->name.empty());
    EXPECT_FALSE(m->comment.empty());
    EXPECT_FALSE(m->muscles.empty());
  }
}

TEST(ProjectModels, ExportThenLoadGivesTheSameModel) {
  for (const std::string& n : names()) {
    SCOPED_TRACE(n);
    const model m = test::project_model(n);
    const auto again = load_model(export_model(m));
    ASSERT_TRUE(again) << again.error().to_string();
    EXPECT_EQ(*again, m);
  }
}

TEST(ProjectModels, StandOnTheGroundAtRest) {
  for (const std::string& n : names()) {
    SCOPED_TRACE(n);
    const model m = test::project_model(n);
    EXPECT_EQ(model_bounds(m).min_y, 0.0);
    for (const mass& p : m.masses) {
      EXPECT_EQ(p.vx, 0.0);
      EXPECT_EQ(p.vy, 0.0);
    }
    // Every spring and muscle starts at its rest length (to rounding).
    auto check = [&](int a, int b, double rest) {
      const double d = std::hypot(m.masses[a].x - m.masses[b].x, m.masses[a].y - m.masses[b].y);
      EXPECT_NEAR(d, rest, 1e-9 * std::max(1.0, rest));
    };
    for (const spring& s : m.springs) check(s.a, s.b, s.rest_length);
    for (const muscle& s : m.muscles) check(s.a, s.b, s.rest_length);
  }
}

TEST(ProjectModels, StayFiniteAndOnStageForSixtySecondsAlone) {
  for (const std::string& n : names()) {
    SCOPED_TRACE(n);
    const model m = test::project_model(n);
    for (const bool inverted : {false, true}) {
      classic::simulation sim(m, nullptr, arena_width, inverted, false, false);
      double worst_x = 0, top = 0;
      bool finite = true;
      while (sim.frame() < frames_for(60)) {
        sim.step();
        const classic::body& b = sim.left();
        for (std::size_t i = 0; i < b.size(); ++i) {
          finite = finite && std::isfinite(b.x[i]) && std::isfinite(b.y[i]);
          worst_x = std::max(worst_x, std::abs(b.x[i]));
          top = std::max(top, b.y[i]);
        }
      }
      EXPECT_TRUE(finite) << (inverted ? "inverted" : "as saved");
      EXPECT_LT(worst_x, 4000) << (inverted ? "inverted" : "as saved");
      EXPECT_LT(top, 1000) << (inverted ? "inverted" : "as saved");
    }
  }
}

TEST(ProjectModels, WalkersAndRollersTravelBothWays) {
  for (const traveller& t : travellers) {
    SCOPED_TRACE(t.name);
    const model m = test::project_model(t.name);
    EXPECT_EQ(natural_direction(m), t.direction);
    const double forward = solo_travel(m, false), back = solo_travel(m, true);
    EXPECT_GE(forward * t.direction, min_travel) << "travelled " << forward << " px as saved";
    EXPECT_GE(-back * t.direction, min_travel) << "travelled " << back << " px inverted";
  }
}

TEST(ProjectModels, TheBulldozerPushesThePocketTripodOut) {
  // The heaviest creature against the lightest, from either side, facing each
  // other (automatic direction): they meet, and the bulldozer wins.
  const model dozer = test::project_model("bulldozer");
  const model tripod = test::project_model("pocket_tripod");
  const bout_result a = run_bout(dozer, tripod, bout_settings{});
  const bout_result b = run_bout(tripod, dozer, bout_settings{});
  EXPECT_TRUE(a.contact);
  EXPECT_TRUE(b.contact);
  EXPECT_EQ(a.result, winner::left) << describe(a);
  EXPECT_EQ(b.result, winner::right) << describe(b);
}

}  // namespace
}  // namespace soda
