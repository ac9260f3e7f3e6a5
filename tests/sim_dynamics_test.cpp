// The simulated fleet's dynamics: multirotor rigid body and limits, ground robot, wind gusts.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_fleet/euler_zyx.hpp"
#include "sim_fleet/ground_robot_model.hpp"
#include "sim_fleet/multirotor_model.hpp"
#include "sim_fleet/wind.hpp"

namespace lf::sim {
namespace {

constexpr double kStep = 0.001;
constexpr double kMass = 0.034;
const Eigen::Vector3d kCalm = Eigen::Vector3d::Zero();

fleet::AttitudeCommand attitude(double roll, double pitch, double yaw_rate, double thrust) {
  fleet::AttitudeCommand command;
  command.roll = roll;
  command.pitch = pitch;
  command.yaw_rate = yaw_rate;
  command.thrust = thrust;
  return command;
}

void run(MultirotorModel& model, const fleet::AttitudeCommand& command, double seconds,
         const Eigen::Vector3d& wind = kCalm) {
  const int steps = static_cast<int>(std::lround(seconds / kStep));
  for (int i = 0; i < steps; ++i) model.step(kStep, command, wind);
}

MultirotorParams without_drag() {
  MultirotorParams params;
  params.drag_linear = 0.0;
  params.drag_quadratic = 0.0;
  return params;
}

TEST(MultirotorModel, HoverThrustWithLevelAttitudeKeepsAltitude) {
  MultirotorModel model(MultirotorParams{}, kMass, kMass, {1.0, 2.0, 1.0}, 0.4);
  run(model, attitude(0, 0, 0, kMass * fleet::kGravity), 10.0);
  EXPECT_NEAR(model.state().position.z(), 1.0, 1e-6);
  EXPECT_NEAR((model.state().position - Eigen::Vector3d(1.0, 2.0, 1.0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(model.state().velocity.norm(), 0.0, 1e-6);
  EXPECT_FALSE(model.state().landed);
}

TEST(MultirotorModel, TiltedAttitudeGivesThrustAlongBodyZMinusGravity) {
  const double roll = 0.2, pitch = -0.15, yaw = 0.7, thrust = 0.4;
  MultirotorModel model(without_drag(), kMass, kMass, {0, 0, 5.0}, yaw);
  const fleet::AttitudeCommand command = attitude(roll, pitch, 0, thrust);
  run(model, command, 2.0);  // the attitude has settled: 2 s is ~29 time constants
  ASSERT_NEAR(model.state().roll, roll, 1e-9);
  ASSERT_NEAR(model.state().pitch, pitch, 1e-9);

  // (T / m) R e_z - g e_z, with body z written out as robot_messages.hpp states it.
  const Eigen::Vector3d body_z_in_yaw_frame(std::cos(roll) * std::sin(pitch), -std::sin(roll),
                                            std::cos(roll) * std::cos(pitch));
  const Eigen::Vector3d expected =
      thrust / kMass * (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * body_z_in_yaw_frame) -
      fleet::kGravity * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((model.state().acceleration - expected).norm(), 0.0, 1e-9);
  EXPECT_NEAR((rotation_zyx(roll, pitch, yaw) * Eigen::Vector3d::UnitZ() -
               Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * body_z_in_yaw_frame)
                  .norm(),
              0.0, 1e-12);

  // The velocity changes by exactly that over the next 0.5 s.
  const Eigen::Vector3d before = model.state().velocity;
  run(model, command, 0.5);
  EXPECT_NEAR(((model.state().velocity - before) / 0.5 - expected).norm(), 0.0, 1e-9);
}

TEST(MultirotorModel, TiltIsLimitedKeepingItsDirection) {
  MultirotorParams params;
  params.max_tilt = 0.5;
  MultirotorModel model(params, kMass, kMass, {0, 0, 5.0}, 0);
  run(model, attitude(1.0, 1.0, 0, kMass * fleet::kGravity), 2.0);
  EXPECT_NEAR(tilt_angle(model.state().roll, model.state().pitch), 0.5, 1e-9);
  EXPECT_NEAR(model.state().roll, model.state().pitch, 1e-12);

  MultirotorModel rolled(params, kMass, kMass, {0, 0, 5.0}, 0);
  run(rolled, attitude(-1.4, 0, 0, kMass * fleet::kGravity), 2.0);
  EXPECT_NEAR(rolled.state().roll, -0.5, 1e-9);
  EXPECT_NEAR(rolled.state().pitch, 0.0, 1e-12);
  // A command inside the limit passes unchanged.
  const fleet::AttitudeCommand inside = rolled.limited(attitude(0.3, -0.2, 0, 0.1));
  EXPECT_DOUBLE_EQ(inside.roll, 0.3);
  EXPECT_DOUBLE_EQ(inside.pitch, -0.2);
}

TEST(MultirotorModel, ThrustAndYawRateAreLimited) {
  MultirotorParams params = without_drag();
  params.max_thrust_to_weight = 1.8;
  params.max_yaw_rate = 2.0;
  MultirotorModel model(params, kMass, kMass, {0, 0, 1.0}, 0);
  EXPECT_DOUBLE_EQ(model.max_thrust(), 1.8 * kMass * fleet::kGravity);
  model.step(kStep, attitude(0, 0, 10.0, 100.0), kCalm);
  EXPECT_DOUBLE_EQ(model.state().thrust, model.max_thrust());
  EXPECT_NEAR(model.state().acceleration.z(), 0.8 * fleet::kGravity, 1e-9);
  EXPECT_NEAR(model.state().yaw, 2.0 * kStep, 1e-12);

  model.step(kStep, attitude(0, 0, 0, -3.0), kCalm);
  EXPECT_DOUBLE_EQ(model.state().thrust, 0.0);
  EXPECT_NEAR(model.state().acceleration.z(), -fleet::kGravity, 1e-9);
}

TEST(MultirotorModel, AttitudeReaches63PercentAtTheTimeConstant) {
  for (const double tau : {0.05, 0.07, 0.1}) {
    MultirotorParams params;
    params.attitude_time_constant = tau;
    MultirotorModel model(params, kMass, kMass, {0, 0, 5.0}, 0);
    run(model, attitude(0.3, -0.2, 0, kMass * fleet::kGravity), tau);
    EXPECT_NEAR(model.state().roll / 0.3, 1.0 - std::exp(-1.0), 1e-6) << "tau " << tau;
    EXPECT_NEAR(model.state().pitch / -0.2, 1.0 - std::exp(-1.0), 1e-6) << "tau " << tau;
  }
}

TEST(MultirotorModel, YawIntegratesTheYawRate) {
  MultirotorModel model(MultirotorParams{}, kMass, kMass, {0, 0, 1.0}, 0.1);
  run(model, attitude(0, 0, 1.2, kMass * fleet::kGravity), 0.5);
  EXPECT_NEAR(model.state().yaw, 0.1 + 0.6, 1e-9);
}

TEST(MultirotorModel, MassMismatchChangesTheAcceleration) {
  const double true_mass = 1.1 * kMass;
  MultirotorModel model(without_drag(), kMass, true_mass, {0, 0, 5.0}, 0);
  EXPECT_DOUBLE_EQ(model.true_mass(), true_mass);
  // The motor limit follows the nominal weight, not the true one.
  EXPECT_DOUBLE_EQ(model.max_thrust(), 2.0 * kMass * fleet::kGravity);
  model.step(kStep, attitude(0, 0, 0, kMass * fleet::kGravity), kCalm);
  EXPECT_NEAR(model.state().acceleration.z(), fleet::kGravity * (1.0 / 1.1 - 1.0), 1e-9);
}

TEST(MultirotorModel, LinearDragDeceleratesAndWindPushes) {
  MultirotorParams params;
  params.drag_linear = 0.02;
  MultirotorModel still_air(params, kMass, kMass, {0, 0, 1.0}, 0);
  const fleet::AttitudeCommand hover = attitude(0, 0, 0, kMass * fleet::kGravity);
  // In a 2 m/s wind along x the body accelerates with the drag of the relative air speed.
  still_air.step(kStep, hover, Eigen::Vector3d(2.0, 0, 0));
  EXPECT_NEAR(still_air.state().acceleration.x(), 0.02 * 2.0 / kMass, 1e-9);
  run(still_air, hover, 20.0, Eigen::Vector3d(2.0, 0, 0));
  EXPECT_NEAR(still_air.state().velocity.x(), 2.0, 1e-3);  // it drifts with the air

  params.drag_linear = 0.0;
  params.drag_quadratic = 0.01;
  MultirotorModel quadratic(params, kMass, kMass, {0, 0, 1.0}, 0);
  quadratic.step(kStep, hover, Eigen::Vector3d(0, -3.0, 0));
  EXPECT_NEAR(quadratic.state().acceleration.y(), -0.01 * 9.0 / kMass, 1e-9);
}

TEST(MultirotorModel, FloorStopsTheFallAndHoldsItLanded) {
  MultirotorModel falling(MultirotorParams{}, kMass, kMass, {1.0, 1.0, 0.5}, 0);
  EXPECT_FALSE(falling.state().landed);
  run(falling, attitude(0, 0, 0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(falling.state().position.z(), 0.0);
  EXPECT_TRUE(falling.state().landed);
  EXPECT_EQ(falling.state().velocity, Eigen::Vector3d::Zero());
  // Tilted but too weak to lift: it stays where it landed.
  const Eigen::Vector3d landed_at = falling.state().position;
  run(falling, attitude(0.3, 0, 0, 0.5 * kMass * fleet::kGravity), 1.0);
  EXPECT_EQ(falling.state().position, landed_at);

  MultirotorModel on_floor(MultirotorParams{}, kMass, kMass, {0, 0, 0}, 0);
  EXPECT_TRUE(on_floor.state().landed);
  run(on_floor, attitude(0, 0, 0, 1.5 * kMass * fleet::kGravity), 0.5);
  EXPECT_FALSE(on_floor.state().landed);
  EXPECT_GT(on_floor.state().position.z(), 0.5);
}

// --- ground robot -----------------------------------------------------------------------------

fleet::VelocityCommand velocity(double vx, double vy, double yaw_rate = 0) {
  fleet::VelocityCommand command;
  command.velocity = {vx, vy};
  command.yaw_rate = yaw_rate;
  return command;
}

TEST(GroundRobotModel, RespectsTheAccelerationLimit) {
  GroundRobotParams params;
  params.max_acceleration = 2.0;
  GroundRobotModel robot(params, {0, 0, 0.05}, 0);
  double largest = 0.0;
  Eigen::Vector2d previous = robot.state().velocity;
  for (int i = 0; i < 3000; ++i) {
    robot.step(kStep, velocity(1.8, -2.4));  // 3 m/s
    largest = std::max(largest, (robot.state().velocity - previous).norm() / kStep);
    previous = robot.state().velocity;
    if (i == 499) {
      // Saturated for the first 0.5 s: the speed grows at exactly a_max.
      EXPECT_NEAR(robot.state().velocity.norm(), 1.0, 1e-9);
      EXPECT_NEAR(robot.state().velocity.normalized().dot(Eigen::Vector2d(0.6, -0.8)), 1.0, 1e-12);
    }
  }
  EXPECT_LE(largest, 2.0 * (1.0 + 1e-9));
  EXPECT_NEAR((robot.state().velocity - Eigen::Vector2d(1.8, -2.4)).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(robot.state().position.z(), 0.05);
}

TEST(GroundRobotModel, SmallStepsFollowTheFirstOrderLag) {
  GroundRobotParams params;
  params.max_acceleration = 100.0;
  params.velocity_time_constant = 0.1;
  GroundRobotModel robot(params, {0, 0, 0}, 0);
  for (int i = 0; i < 100; ++i) robot.step(kStep, velocity(0.5, 0));
  EXPECT_NEAR(robot.state().velocity.x(), 0.5 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(GroundRobotModel, SpeedAndYawRateAreLimited) {
  GroundRobotParams params;
  params.max_speed = 1.0;
  params.max_yaw_rate = 1.0;
  GroundRobotModel robot(params, {0, 0, 0}, 0);
  for (int i = 0; i < 5000; ++i) robot.step(kStep, velocity(3.0, 0, 5.0));
  EXPECT_NEAR(robot.state().velocity.norm(), 1.0, 1e-9);
  EXPECT_NEAR(robot.state().yaw_rate, 1.0, 1e-9);
  const double yaw = robot.state().yaw;
  EXPECT_NEAR(robot.orientation().angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
}

// --- wind -------------------------------------------------------------------------------------

TEST(WindGust, HasTheConfiguredSpreadAndCorrelation) {
  WindParams params;
  params.mean = {1.0, 0.0, 0.0};
  params.gust_std = 0.5;
  params.vertical_gust_std = 0.1;
  params.correlation_time = 1.0;
  WindGust wind(params, 42);
  const double dt = 0.5;
  const int n = 100000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), squares = Eigen::Vector3d::Zero();
  double lagged = 0.0;
  Eigen::Vector3d previous = wind.velocity() - params.mean;
  for (int i = 0; i < n; ++i) {
    wind.advance(dt);
    const Eigen::Vector3d gust = wind.velocity() - params.mean;
    sum += gust;
    squares += gust.cwiseProduct(gust);
    lagged += gust.y() * previous.y();
    previous = gust;
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d deviation = (squares / n - mean.cwiseProduct(mean)).cwiseSqrt();
  EXPECT_NEAR(deviation.x(), 0.5, 0.5 * 0.03);
  EXPECT_NEAR(deviation.y(), 0.5, 0.5 * 0.03);
  EXPECT_NEAR(deviation.z(), 0.1, 0.1 * 0.03);
  EXPECT_NEAR(mean.norm(), 0.0, 0.02);
  EXPECT_NEAR(lagged / n / 0.25, std::exp(-dt / params.correlation_time), 0.03);
}

TEST(WindGust, IsDeterministicForASeedAndCalmWithoutGusts) {
  WindParams params;
  params.gust_std = 1.0;
  WindGust a(params, 7), b(params, 7), c(params, 8);
  for (int i = 0; i < 1000; ++i) {
    a.advance(0.01);
    b.advance(0.01);
    c.advance(0.01);
  }
  EXPECT_EQ(a.velocity(), b.velocity());
  EXPECT_NE(a.velocity(), c.velocity());

  WindParams steady;
  steady.mean = {0.3, -0.2, 0.0};
  WindGust calm(steady, 1);
  calm.advance(1.0);
  EXPECT_EQ(calm.velocity(), steady.mean);
}

}  // namespace
}  // namespace lf::sim
