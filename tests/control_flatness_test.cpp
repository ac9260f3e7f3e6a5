// The multirotor flatness map against the model a = (T/m) R(roll, pitch, yaw) e_z - g e_z (round
// trips and each limit), and the ground robots' velocity integrator with its limits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control_agents/flatness_map.hpp"
#include "control_agents/velocity_integrator.hpp"

namespace lf::control {
namespace {

constexpr double kMass = 0.8;
constexpr double kG = fleet::kGravity;

// R = Rz(yaw) Ry(pitch) Rx(roll), built independently of flatness_map.cpp.
Eigen::Vector3d model_acceleration(const fleet::AttitudeCommand& command, double yaw) {
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(command.pitch, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(command.roll, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  return command.thrust / kMass * rotation.col(2) - kG * Eigen::Vector3d::UnitZ();
}

double tilt(const fleet::AttitudeCommand& command) {
  return std::acos(body_z_axis(command.roll, command.pitch, 0).z());
}

TEST(ControlFlatness, HoverIsLevelAtWeight) {
  const FlatnessMap map(kMass, {});
  const FlatnessOutput out =
      map.attitude_for(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.2, 0.3);
  EXPECT_NEAR(out.attitude.roll, 0, 1e-12);
  EXPECT_NEAR(out.attitude.pitch, 0, 1e-12);
  EXPECT_NEAR(out.attitude.thrust, kMass * kG, 1e-12);
  EXPECT_DOUBLE_EQ(out.attitude.yaw_rate, 0.3);
}

TEST(ControlFlatness, RoundTripThroughTheModelIsExactWhenUnclipped) {
  const FlatnessMap map(kMass, {});
  std::mt19937 random(7);
  std::uniform_real_distribution<double> horizontal(-3, 3), vertical(-3, 5), yaw(-M_PI, M_PI),
      bias(-0.5, 0.5);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d a(horizontal(random), horizontal(random), vertical(random));
    const Eigen::Vector3d d(bias(random), bias(random), bias(random));
    const double psi = yaw(random);
    const FlatnessOutput out = map.attitude_for(a, d, psi, 0);
    ASSERT_FALSE(out.descent_limited || out.tilt_limited || out.thrust_limited) << a.transpose();
    // The model gives the input minus the bias it compensates; both inverses agree.
    EXPECT_LT((model_acceleration(out.attitude, psi) - (a - d)).norm(), 1e-9) << a.transpose();
    EXPECT_LT((acceleration_from_attitude(out.attitude, psi, kMass) - (a - d)).norm(), 1e-9);
    EXPECT_LT((out.model_acceleration - (a - d)).norm(), 1e-9);
  }
}

TEST(ControlFlatness, SignConventions) {
  const FlatnessMap map(kMass, {});
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  // Forward (+x at yaw 0) needs pitch up, left (+y) a negative roll.
  EXPECT_GT(map.attitude_for({1, 0, 0}, none, 0, 0).attitude.pitch, 0);
  EXPECT_LT(map.attitude_for({0, 1, 0}, none, 0, 0).attitude.roll, 0);
  // Facing +y, world +x is to the robot's right: a positive roll.
  const FlatnessOutput facing_y = map.attitude_for({1, 0, 0}, none, M_PI / 2, 0);
  EXPECT_GT(facing_y.attitude.roll, 0);
  EXPECT_NEAR(facing_y.attitude.pitch, 0, 1e-12);
}

TEST(ControlFlatness, NeverCommandsFreeFall) {
  const FlatnessLimits limits{.max_downward_acceleration = 4};
  const FlatnessMap map(kMass, limits);
  const FlatnessOutput out = map.attitude_for({0, 0, -30}, Eigen::Vector3d::Zero(), 0, 0);
  EXPECT_TRUE(out.descent_limited);
  EXPECT_NEAR(out.model_acceleration.z(), -4, 1e-12);
  EXPECT_NEAR(out.attitude.thrust, kMass * (kG - 4), 1e-12);
  // A bias pushing up counts towards the floor as well.
  const FlatnessOutput biased = map.attitude_for({0, 0, 0}, {0, 0, 8}, 0, 0);
  EXPECT_TRUE(biased.descent_limited);
  EXPECT_NEAR(biased.attitude.thrust, kMass * (kG - 4), 1e-12);
}

TEST(ControlFlatness, TiltLimitKeepsTheVerticalPart) {
  const FlatnessLimits limits{.max_tilt = 0.4};
  const FlatnessMap map(kMass, limits);
  const FlatnessOutput out = map.attitude_for({20, -10, 0.5}, Eigen::Vector3d::Zero(), 0.3, 0);
  EXPECT_TRUE(out.tilt_limited);
  EXPECT_FALSE(out.thrust_limited);
  EXPECT_NEAR(tilt(out.attitude), 0.4, 1e-9);
  const Eigen::Vector3d achieved = model_acceleration(out.attitude, 0.3);
  EXPECT_NEAR(achieved.z(), 0.5, 1e-9);
  // Same horizontal direction as asked.
  EXPECT_NEAR(achieved.head<2>().normalized().dot(Eigen::Vector2d(20, -10).normalized()), 1, 1e-9);
}

TEST(ControlFlatness, ThrustLimit) {
  const FlatnessLimits limits{.max_tilt = 1.2, .max_thrust_to_weight = 1.5};
  const FlatnessMap map(kMass, limits);
  const double max_thrust = 1.5 * kMass * kG;
  const FlatnessOutput climb = map.attitude_for({0, 0, 20}, Eigen::Vector3d::Zero(), 0, 0);
  EXPECT_TRUE(climb.thrust_limited);
  EXPECT_NEAR(climb.attitude.thrust, max_thrust, 1e-9);
  // Climbing hard and sideways: the horizontal part gives way first.
  const FlatnessOutput both = map.attitude_for({10, 0, 3}, Eigen::Vector3d::Zero(), 0, 0);
  EXPECT_TRUE(both.thrust_limited);
  EXPECT_NEAR(both.attitude.thrust, max_thrust, 1e-9);
  EXPECT_NEAR(model_acceleration(both.attitude, 0).z(), 3, 1e-9);
  EXPECT_EQ(max_thrust, map.max_thrust());
}

TEST(ControlGroundIntegrator, IntegratesWithinAccelerationAndSpeedLimits) {
  const GroundLimits limits{.max_speed = 1.0, .max_acceleration = 2.0, .max_velocity_lead = 0.5};
  VelocityIntegrator integrator(limits);
  const double dt = 0.01;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  for (int k = 0; k < 200; ++k) {
    // The robot follows its command exactly.
    const Eigen::Vector2d command = integrator.step({30, 40}, previous, dt);
    EXPECT_LE((command - previous).norm(), 2.0 * dt + 1e-12);
    EXPECT_LE(command.norm(), 1.0 + 1e-12);
    previous = command;
  }
  EXPECT_NEAR(previous.norm(), 1.0, 1e-12);
  EXPECT_NEAR(previous.normalized().dot(Eigen::Vector2d(0.6, 0.8)), 1, 1e-12);
}

TEST(ControlGroundIntegrator, DoesNotWindUpWhenTheRobotIsStuck) {
  VelocityIntegrator integrator(GroundLimits{.max_speed = 2, .max_velocity_lead = 0.3});
  for (int k = 0; k < 500; ++k) integrator.step({1, 0}, Eigen::Vector2d::Zero(), 0.01);
  EXPECT_LE(integrator.command().norm(), 0.3 + 0.01 + 1e-12);
}

TEST(ControlGroundIntegrator, BrakesToStandstillAtTheAccelerationLimit) {
  VelocityIntegrator integrator(GroundLimits{.max_acceleration = 2});
  integrator.reset({1.2, -0.9});  // 1.5 m/s: 0.75 s to stop
  int steps = 0;
  while (integrator.command().norm() > 0 && steps < 1000) {
    const double before = integrator.command().norm();
    integrator.brake(0.01);
    EXPECT_LE(before - integrator.command().norm(), 2 * 0.01 + 1e-12);
    ++steps;
  }
  EXPECT_NEAR(steps, 75, 1);
}

}  // namespace
}  // namespace lf::control
