// The individual classic rules, each against hand-worked cases of the 2008
// arithmetic (physics doc sections 6, 7, 12).
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "soda/classic/geometry.hpp"
#include "soda/classic/ground.hpp"
#include "soda/classic/muscle_length.hpp"
#include "soda/classic/score.hpp"
#include "soda/classic/speed_limit.hpp"
#include "soda/classic/spring_force.hpp"

namespace soda::classic {
namespace {

TEST(ClassicRules, SpeedLimitIsPerAxis) {
  EXPECT_EQ(limit_speed(12.5), 10.0);
  EXPECT_EQ(limit_speed(-10.0000001), -10.0);
  EXPECT_EQ(limit_speed(10.0), 10.0);
  EXPECT_EQ(limit_speed(-3.25), -3.25);
  EXPECT_TRUE(std::isnan(limit_speed(std::nan(""))));
}

TEST(ClassicRules, GroundReflectsDownwardSpeedAndDampsSliding) {
  double px = 5, py = -2, vx = 4, vy = -8;
  apply_ground(px, py, vx, vy);
  EXPECT_EQ(py, 0.0);
  EXPECT_EQ(vy, 6.0);  // -8 * -0.75
  EXPECT_EQ(vx, 0.4);
  EXPECT_EQ(px, 5.0);  // already moved with the undamped vx
  px = 1, py = 0, vx = 1, vy = 2;  // exactly on the ground, moving up: stays up-going
  apply_ground(px, py, vx, vy);
  EXPECT_EQ(vy, 2.0);
  EXPECT_EQ(vx, 0.1);
  px = 1, py = 0.5, vx = 1, vy = -0.25;  // above the ground: untouched
  apply_ground(px, py, vx, vy);
  EXPECT_EQ(py, 0.5);
  EXPECT_EQ(vx, 1.0);
}

TEST(ClassicRules, ScoreTruncatesTowardsZero) {
  EXPECT_EQ(bout_score(415, 435, 0), 42);    // no contact: (415 + 435) / 20 = 42.5
  EXPECT_EQ(bout_score(400, 410, 425), -2);  // (-25 + -15) / 20
  EXPECT_EQ(bout_score(430, 425, 425), 0);   // 5 / 20: a draw
  EXPECT_EQ(bout_score(380, 425, 425), -2);  // -45 / 20 = -2.25
  EXPECT_EQ(bout_score(std::nan(""), 1, 0), 0);
}

TEST(ClassicRules, SegmentsIntersectAsClosedSegments) {
  EXPECT_TRUE(segments_intersect(0, 0, 2, 2, 0, 2, 2, 0));   // cross
  EXPECT_TRUE(segments_intersect(0, 0, 2, 0, 2, 0, 3, 5));   // touching ends
  EXPECT_TRUE(segments_intersect(0, 0, 4, 0, 1, 0, 2, 0));   // collinear overlap
  EXPECT_FALSE(segments_intersect(0, 0, 1, 0, 2, 0, 3, 0));  // collinear apart
  EXPECT_FALSE(segments_intersect(0, 0, 1, 1, 0, 1, 0.4, 0.6));
  EXPECT_TRUE(segments_intersect(1, 1, 1, 1, 0, 0, 2, 2));   // a still point on the line
  EXPECT_FALSE(segments_intersect(1, 1.5, 1, 1.5, 0, 0, 2, 2));
}

TEST(ClassicRules, SideOfLineFollowsThe2008Conventions) {
  EXPECT_EQ(side_of_line(0, -1, 0, 1), -1);  // below a rising line
  EXPECT_EQ(side_of_line(0, 1, 0, 1), 1);
  EXPECT_EQ(side_of_line(2, 2, 0, 1), 0);
  EXPECT_EQ(side_of_line(0, 1, 0, -1), -1);  // above a falling line
  EXPECT_EQ(side_of_line(0, -1, 0, -1), 1);
  EXPECT_EQ(side_of_line(0, -1, 0, 0), 1);   // horizontal: always 1
  EXPECT_EQ(side_of_line(0, 0, 0, 0), 1);
  EXPECT_EQ(side_of_line(0, 0, 0, std::nan("")), 1);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(side_of_line(5, 0, -inf, inf), 1);  // NaN residual
}

TEST(ClassicRules, SpringPullsWhenStretchedAndPushesWhenCompressed) {
  body b;
  b.x = {0, 3};
  b.y = {0, 4};
  b.ax = {0, 0};
  b.ay = {0, 0};
  b.k = 0.5;
  apply_spring_force(b, {0, 1, 4.0, 0, 0}, 4.0);  // length 5, rest 4: pulled together by 0.5
  EXPECT_DOUBLE_EQ(b.ax[0], 0.3);
  EXPECT_DOUBLE_EQ(b.ay[0], 0.4);
  EXPECT_DOUBLE_EQ(b.ax[1], -0.3);
  EXPECT_DOUBLE_EQ(b.ay[1], -0.4);
  b.ax = {0, 0};
  b.ay = {0, 0};
  apply_spring_force(b, {0, 1, 6.0, 0, 0}, 6.0);  // compressed: pushed apart
  EXPECT_DOUBLE_EQ(b.ax[0], -0.3);
  EXPECT_DOUBLE_EQ(b.ay[1], 0.4);
  b.ax = {0, 0};
  b.ay = {0, 0};
  apply_spring_force(b, {0, 1, 5.0, 0, 0}, 5.0);  // at rest: nothing
  b.x = {1, 1};
  b.y = {2, 2};
  apply_spring_force(b, {0, 1, 5.0, 0, 0}, 5.0);  // ends coincide: nothing
  EXPECT_EQ(b.ax[0], 0.0);
  EXPECT_EQ(b.ay[1], 0.0);
}

TEST(ClassicRules, MuscleLengthFollowsTheWave) {
  body b;
  b.wave_amplitude = 0.5;
  b.wave_phase = 0.25;
  b.wave_speed = 0.01;
  // A muscle of phase 0.5: sin(2 pi 0.5) = 0, cos = -1.
  const link m{0, 1, 100.0, 1.0, 0.5, std::sin(std::numbers::pi), std::cos(std::numbers::pi)};
  b.counter = 0;  // sin(2 pi (0.5 - 0.25)) = 1
  EXPECT_DOUBLE_EQ(muscle_length(b, m, wave_at(b)), 150.0);
  b.counter = 50;  // sin(2 pi (0.5 + 0.5 - 0.25)) = -1
  EXPECT_DOUBLE_EQ(muscle_length(b, m, wave_at(b)), 50.0);
  b.counter = -25;  // a flipped clock runs backwards: sin(0) = 0
  EXPECT_NEAR(muscle_length(b, m, wave_at(b)), 100.0, 1e-12);
  // The same as the direct formula of the 2008 engine, to rounding.
  for (const double n : {0.0, 1.0, 17.0, -333.0, 2999.0}) {
    b.counter = n;
    const double direct = 100.0 * (1.0 + 0.5 * 1.0 * std::sin((((0.01 * n) + 0.5) - 0.25) * 2.0 * std::numbers::pi));
    EXPECT_NEAR(muscle_length(b, m, wave_at(b)), direct, 1e-12) << n;
  }
}

}  // namespace
}  // namespace soda::classic
