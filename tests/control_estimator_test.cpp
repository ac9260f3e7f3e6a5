// The pose estimator: convergence on noisy tracks, yaw from quaternions through the +-pi wrap,
// and measurement latency (late in order, out of order, too old, after a gap).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control_agents/angles.hpp"
#include "control_agents/state_estimator.hpp"

namespace lf::control {
namespace {

using fleet::nanoseconds;
using fleet::TimeNs;

constexpr TimeNs kT0 = 5'000'000'000;

Eigen::Quaterniond from_euler(double yaw, double pitch, double roll) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

TEST(ControlAngles, WrapAndYawFromQuaternion) {
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3 + 8 * M_PI), 0.3, 1e-12);
  for (const double yaw : {-3.0, -1.0, 0.0, 0.7, 2.9})
    for (const double tilt : {-0.4, 0.0, 0.3}) {
      EXPECT_NEAR(yaw_from_quaternion(from_euler(yaw, tilt, -tilt)), yaw, 1e-12);
      Eigen::Quaterniond scaled = from_euler(yaw, tilt, 0.2);
      scaled.coeffs() *= 3;  // not normalised
      EXPECT_NEAR(yaw_from_quaternion(scaled), yaw, 1e-12);
    }
}

TEST(ControlEstimator, ConvergesOnANoisyConstantVelocityTrack) {
  PoseEstimator estimator;
  std::mt19937 random(1);
  std::normal_distribution<double> noise(0, 0.001);
  const Eigen::Vector3d start(1, -2, 0.5), velocity(0.8, -0.3, 0.2);
  double position_sum = 0, velocity_sum = 0, worst_position = 0, worst_velocity = 0;
  int samples = 0;
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 100 Hz
    const double t = 0.01 * k;
    const Eigen::Vector3d truth = start + velocity * t;
    const Eigen::Vector3d measured =
        truth + Eigen::Vector3d(noise(random), noise(random), noise(random));
    estimator.add_pose(kT0 + nanoseconds(t), measured, 0.5 + noise(random));
    if (t < 2) continue;  // converged by then
    const EstimatedState estimate = estimator.estimate_at(kT0 + nanoseconds(t));
    const double position_error = (estimate.position - truth).norm();
    const double velocity_error = (estimate.velocity - velocity).norm();
    position_sum += position_error * position_error;
    velocity_sum += velocity_error * velocity_error;
    worst_position = std::max(worst_position, position_error);
    worst_velocity = std::max(worst_velocity, velocity_error);
    ++samples;
  }
  // 3D errors; the measurement noise alone is sqrt(3) mm.
  EXPECT_LT(std::sqrt(position_sum / samples), 0.0012);
  EXPECT_LT(std::sqrt(velocity_sum / samples), 0.04);
  EXPECT_LT(worst_position, 0.003);
  EXPECT_LT(worst_velocity, 0.1);
  EXPECT_NEAR(estimator.estimate_at(kT0 + nanoseconds(10.0)).yaw, 0.5, 0.005);
}

TEST(ControlEstimator, TracksConstantAccelerationAndPredictsAhead) {
  PoseEstimator estimator;
  const Eigen::Vector3d acceleration(0.5, 0, -1);
  const auto truth = [&](double t) { return Eigen::Vector3d(0.5 * acceleration * t * t); };
  for (int k = 0; k <= 300; ++k)
    estimator.add_pose(kT0 + nanoseconds(0.01 * k), truth(0.01 * k), 0);
  const EstimatedState now = estimator.estimate_at(kT0 + nanoseconds(3.0));
  EXPECT_LT((now.acceleration - acceleration).norm(), 0.05);
  EXPECT_LT((now.velocity - 3.0 * acceleration).norm(), 0.01);
  // 20 ms ahead of the newest pose: propagated with the model.
  const EstimatedState ahead = estimator.estimate_at(kT0 + nanoseconds(3.02));
  EXPECT_LT((ahead.position - truth(3.02)).norm(), 1e-3);
  // Never before the newest measurement.
  EXPECT_EQ(estimator.estimate_at(kT0).position, now.position);
}

TEST(ControlEstimator, YawIsContinuousThroughTheWrap) {
  PoseEstimator estimator;
  const double rate = 1.5;  // rad/s, passes +pi about every 4 s
  double worst = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    const double yaw = wrap_angle(2.5 + rate * t);
    estimator.add_pose(kT0 + nanoseconds(t), Eigen::Vector3d::Zero(),
                       yaw_from_quaternion(from_euler(yaw, 0.1, 0)));
    if (t < 1) continue;
    const EstimatedState estimate = estimator.estimate_at(kT0 + nanoseconds(t));
    worst = std::max(worst, std::abs(wrap_angle(estimate.yaw - yaw)));
    EXPECT_NEAR(estimate.yaw_rate, rate, 0.05) << t;
    EXPECT_LT(std::abs(estimate.yaw), M_PI + 1e-9);
  }
  EXPECT_LT(worst, 0.01);
}

TEST(ControlEstimator, LateMeasurementsDoNotGoBackInTime) {
  EstimatorOptions options;
  options.max_measurement_lag = 0.05;
  PoseEstimator estimator(options);
  const Eigen::Vector3d velocity(1, 0, 0);
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    ASSERT_NE(estimator.add_pose(kT0 + nanoseconds(t), velocity * t, 0), PoseUse::dropped_too_late);
  }
  const TimeNs newest = kT0 + nanoseconds(2.0);
  EXPECT_EQ(estimator.newest_stamp(), newest);
  // 30 ms out of order: applied at the newest time, shifted along the motion, so a consistent
  // measurement leaves the estimate where it was.
  const EstimatedState before = estimator.estimate_at(newest);
  EXPECT_EQ(estimator.add_pose(newest - nanoseconds(0.03), velocity * 1.97, 0),
            PoseUse::applied_late);
  EXPECT_EQ(estimator.newest_stamp(), newest);
  EXPECT_LT((estimator.estimate_at(newest).position - before.position).norm(), 1e-4);
  // Older than the allowed lag: dropped.
  EXPECT_EQ(estimator.add_pose(newest - nanoseconds(0.2), Eigen::Vector3d(9, 9, 9), 0),
            PoseUse::dropped_too_late);
  EXPECT_LT((estimator.estimate_at(newest).position - before.position).norm(), 1e-4);
}

TEST(ControlEstimator, RestartsAfterAGapAndCapsExtrapolation) {
  EstimatorOptions options;
  options.restart_gap = 0.5;
  options.max_extrapolation = 0.3;
  PoseEstimator estimator(options);
  EXPECT_FALSE(estimator.initialised());
  EXPECT_EQ(estimator.add_pose(kT0, Eigen::Vector3d::Zero(), 0), PoseUse::initialised);
  for (int k = 1; k <= 100; ++k)
    estimator.add_pose(kT0 + nanoseconds(0.01 * k), Eigen::Vector3d(0.01 * k, 0, 0), 0);
  // Extrapolated 0.3 s at most.
  const EstimatedState far = estimator.estimate_at(kT0 + nanoseconds(5.0));
  EXPECT_NEAR(far.position.x(), 1.3, 0.01);
  // A pose after a 2 s gap restarts the filters there, at rest.
  EXPECT_EQ(estimator.add_pose(kT0 + nanoseconds(3.0), Eigen::Vector3d(-1, 2, 0), 1.0),
            PoseUse::initialised);
  const EstimatedState restarted = estimator.estimate_at(kT0 + nanoseconds(3.0));
  EXPECT_LT((restarted.position - Eigen::Vector3d(-1, 2, 0)).norm(), 1e-12);
  EXPECT_LT(restarted.velocity.norm(), 1e-12);
  EXPECT_NEAR(restarted.yaw, 1.0, 1e-12);
}

}  // namespace
}  // namespace lf::control
