// Walkers that slow down to turn: the legs' speed profiles, the corners' speeds, and a scripted
// obstacle walking them without a jump in position or speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim_fleet/scripted_obstacle.hpp"
#include "sim_fleet/walking_profile.hpp"

namespace lf::sim {
namespace {

TEST(WalkingLeg, SpeedsUpCruisesAndSlowsDownAtTheGivenRate) {
  const WalkingLeg leg(2.0, 0.0, 0.0, 1.0, 1.0);  // 0.5 m up, 1 m at 1 m/s, 0.5 m down
  EXPECT_DOUBLE_EQ(leg.duration(), 3.0);
  EXPECT_DOUBLE_EQ(leg.distance_at(0.5), 0.125);
  EXPECT_DOUBLE_EQ(leg.speed_at(0.5), 0.5);
  EXPECT_DOUBLE_EQ(leg.distance_at(1.5), 1.0);
  EXPECT_DOUBLE_EQ(leg.speed_at(1.5), 1.0);
  EXPECT_DOUBLE_EQ(leg.distance_at(2.5), 1.875);
  EXPECT_DOUBLE_EQ(leg.speed_at(2.5), 0.5);
  EXPECT_DOUBLE_EQ(leg.distance_at(3.0), 2.0);
  EXPECT_DOUBLE_EQ(leg.distance_at(7.0), 2.0);  // clamped
}

TEST(WalkingLeg, AShortLegPeaksBelowCruiseSpeed) {
  const WalkingLeg leg(0.5, 0.0, 0.0, 1.0, 1.0);  // up and down meet at sqrt(0.5) m/s
  EXPECT_NEAR(leg.duration(), 2 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(leg.distance_at(leg.duration() / 2), 0.25, 1e-12);
  EXPECT_NEAR(leg.speed_at(leg.duration() / 2), std::sqrt(0.5), 1e-9);
}

TEST(WalkingLeg, NoAccelerationLimitWalksTheWholeLegAtCruiseSpeed) {
  const WalkingLeg leg(2.0, 0.0, 0.0, 0.8, 0.0);
  EXPECT_DOUBLE_EQ(leg.duration(), 2.5);
  EXPECT_DOUBLE_EQ(leg.speed_at(0.0), 0.8);
  EXPECT_DOUBLE_EQ(leg.distance_at(1.25), 1.0);
}

TEST(CornerSpeeds, StopForTurnsFromARightAngleAndKeepSpeedOnStraights) {
  // A line walked there and back through a middle point: turn back at the ends, straight on
  // in the middle.
  const std::vector<double> lengths = {1.0, 1.0, 2.0};
  const std::vector<double> cosines = {-1.0, 1.0, -1.0};
  const auto corners = corner_speeds(lengths, cosines, 0.8, 1.0);
  ASSERT_EQ(corners.size(), 3u);
  EXPECT_DOUBLE_EQ(corners[0], 0.0);
  EXPECT_DOUBLE_EQ(corners[1], 0.8);
  EXPECT_DOUBLE_EQ(corners[2], 0.0);
  // A right angle stops the walker; 60 degrees halves the speed.
  EXPECT_DOUBLE_EQ(corner_speeds({1, 1}, {0.0, 0.5}, 0.8, 1.0)[0], 0.0);
  EXPECT_DOUBLE_EQ(corner_speeds({1, 1}, {0.0, 0.5}, 0.8, 1.0)[1], 0.4);
}

TEST(CornerSpeeds, WithoutAnAccelerationLimitAreAllTheWalkingSpeed) {
  EXPECT_EQ(corner_speeds({1.0, 2.0}, {-1.0, -1.0}, 0.8, 0.0), (std::vector<double>{0.8, 0.8}));
}

TEST(CornerSpeeds, AreLoweredWhereALegIsTooShortToReachThem) {
  // Straight on at corner 1, but only 0.02 m after a stop: at most sqrt(2 * 1 * 0.02) = 0.2.
  const auto corners = corner_speeds({0.02, 1.0, 1.0}, {-1.0, 1.0, -1.0}, 0.8, 1.0);
  EXPECT_NEAR(corners[1], 0.2, 1e-12);
}

// Samples a walker finely: no jump in position, speed within limits, acceleration bounded.
void expect_smooth_walk(const ScriptedObstacle& walker, double duration, double max_speed,
                        double max_acceleration) {
  const double dt = 1e-3;
  Eigen::Vector3d last_velocity = walker.velocity_at(0);
  Eigen::Vector3d last_centre = walker.centre_at(0);
  for (double t = dt; t < duration; t += dt) {
    const Eigen::Vector3d centre = walker.centre_at(t);
    const Eigen::Vector3d velocity = walker.velocity_at(t);
    ASSERT_LE((centre - last_centre).norm(), max_speed * dt + 1e-9) << "t = " << t;
    ASSERT_LE(velocity.norm(), max_speed + 1e-9) << "t = " << t;
    ASSERT_LE((velocity - last_velocity).norm(), max_acceleration * dt + 1e-6) << "t = " << t;
    last_centre = centre;
    last_velocity = velocity;
  }
}

TEST(ScriptedObstacle, WithAnAccelerationLimitStopsToTurnBackAndNeverJumps) {
  ScriptedObstacleSpec spec;
  spec.id = "walker";
  spec.waypoints = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0)};
  spec.speed = 1.0;
  spec.max_acceleration = 1.0;
  const ScriptedObstacle walker(spec);
  // 3 s out (as WalkingLeg above), 3 s back.
  EXPECT_TRUE(walker.centre_at(3.0).isApprox(Eigen::Vector3d(2, 0, 0)));
  EXPECT_NEAR(walker.velocity_at(3.0).norm(), 0.0, 1e-9);
  EXPECT_TRUE(walker.velocity_at(1.5).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(walker.velocity_at(4.5).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(walker.centre_at(6.0).isZero(1e-9));
  expect_smooth_walk(walker, 12.0, 1.0, 1.0);
}

TEST(ScriptedObstacle, WithoutAnAccelerationLimitTurnsBackAtFullSpeed) {
  ScriptedObstacleSpec spec;
  spec.id = "walker";
  spec.waypoints = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0)};
  spec.speed = 1.0;
  const ScriptedObstacle walker(spec);
  EXPECT_TRUE(walker.velocity_at(1.999).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(walker.velocity_at(2.001).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(walker.centre_at(4.0).isZero(1e-9));
}

TEST(ScriptedObstacle, ASquareWalkStopsAtEachCornerAndANegativeAccelerationIsNamed) {
  ScriptedObstacleSpec spec;
  spec.id = "square";
  spec.waypoints = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
                    Eigen::Vector3d(0, 1, 0)};
  spec.speed = 0.8;
  spec.max_acceleration = 1.5;
  const ScriptedObstacle walker(spec);
  expect_smooth_walk(walker, 20.0, 0.8, 1.5);
  spec.max_acceleration = -1;
  try {
    ScriptedObstacle bad(spec);
    FAIL() << "a negative max_acceleration was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'square': max_acceleration"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace lf::sim
