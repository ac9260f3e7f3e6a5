// Motion capture: sample rate, Gaussian position and orientation noise of the configured spread,
// and latency (a sample delivered at t is stamped t - latency and holds the pose of that time).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_fleet/euler_zyx.hpp"
#include "sim_fleet/motion_capture.hpp"

namespace lf::sim {
namespace {

constexpr fleet::TimeNs kMs = 1'000'000;

fleet::Pose pose_of(const std::string& robot, const Eigen::Vector3d& position,
                    const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity()) {
  fleet::Pose pose;
  pose.robot = robot;
  pose.position = position;
  pose.orientation = orientation;
  return pose;
}

TEST(MotionCapture, NoiseHasTheConfiguredStandardDeviation) {
  MotionCaptureParams params;
  params.rate_hz = 200.0;
  params.position_std = 0.001;
  params.orientation_std = 0.004;
  params.latency = 0;
  MotionCapture capture(params, 0, 5);
  const Eigen::Vector3d truth(1.0, -2.0, 0.7);
  const Eigen::Quaterniond attitude = orientation_zyx(0.1, -0.2, 1.0);
  const int n = 40000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), squares = Eigen::Vector3d::Zero();
  Eigen::Vector3d angle_squares = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const fleet::TimeNs t = i * capture.period();
    ASSERT_TRUE(capture.due(t));
    capture.measure(t, {pose_of("cf01", truth, attitude)});
    const std::vector<fleet::Pose> delivered = capture.take_delivered(t);
    ASSERT_EQ(delivered.size(), 1u);
    const Eigen::Vector3d error = delivered[0].position - truth;
    sum += error;
    squares += error.cwiseProduct(error);
    const Eigen::AngleAxisd rotation(attitude.conjugate() * delivered[0].orientation);
    const Eigen::Vector3d rotation_vector = rotation.angle() * rotation.axis();
    angle_squares += rotation_vector.cwiseProduct(rotation_vector);
    EXPECT_NEAR(delivered[0].orientation.norm(), 1.0, 1e-12);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d deviation = (squares / n).cwiseSqrt();
  const Eigen::Vector3d angle_deviation = (angle_squares / n).cwiseSqrt();
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(mean[axis], 0.0, 4 * 0.001 / std::sqrt(n)) << axis;
    EXPECT_NEAR(deviation[axis], 0.001, 0.001 * 0.02) << axis;
    EXPECT_NEAR(angle_deviation[axis], 0.004, 0.004 * 0.02) << axis;
  }
}

TEST(MotionCapture, SamplesAtItsRate) {
  MotionCaptureParams params;
  params.rate_hz = 120.0;  // does not divide 1 ms: stamps jitter but stay truthful
  MotionCapture capture(params, 0, 1);
  int samples = 0;
  for (fleet::TimeNs t = 0; t < 1000 * kMs; t += kMs) {
    if (!capture.due(t)) continue;
    capture.measure(t, {pose_of("a", Eigen::Vector3d::Zero())});
    ++samples;
  }
  EXPECT_EQ(samples, 120);
}

TEST(MotionCapture, LatencyDelaysEverySampleByExactlyIt) {
  MotionCaptureParams params;
  params.rate_hz = 100.0;
  params.position_std = 0.0;
  params.orientation_std = 0.0;
  params.latency = 25 * kMs;
  MotionCapture capture(params, 0, 1);
  // The robot is at x = t (metres, t in seconds); step 1 ms.
  std::vector<fleet::Pose> delivered;
  for (fleet::TimeNs t = 0; t <= 500 * kMs; t += kMs) {
    if (capture.due(t)) {
      capture.measure(t, {pose_of("a", {fleet::seconds(t), 0, 0}), pose_of("b", {0, 0, 1})});
    }
    for (fleet::Pose& pose : capture.take_delivered(t)) {
      EXPECT_EQ(pose.stamp + params.latency, t) << "delivered late";
      delivered.push_back(std::move(pose));
    }
  }
  // Stamps 0 .. 470 ms were delivered by 500 ms; 480, 490 and 500 are still in flight.
  ASSERT_EQ(delivered.size(), 2u * 48);
  EXPECT_EQ(delivered.back().stamp, 470 * kMs);
  for (const fleet::Pose& pose : delivered) {
    if (pose.robot == "a") {
      EXPECT_DOUBLE_EQ(pose.position.x(), fleet::seconds(pose.stamp));
    }
  }
  const std::vector<fleet::Pose> at_505 = capture.take_delivered(505 * kMs);
  ASSERT_EQ(at_505.size(), 2u);
  EXPECT_EQ(at_505[0].stamp, 480 * kMs);
  EXPECT_EQ(capture.take_delivered(10'000 * kMs).size(), 4u);  // 490 and 500, once
  EXPECT_TRUE(capture.take_delivered(10'000 * kMs).empty());
}

TEST(MotionCapture, IsDeterministicForASeed) {
  MotionCaptureParams params;
  MotionCapture a(params, 0, 11), b(params, 0, 11), c(params, 0, 12);
  const fleet::Pose truth = pose_of("a", {1, 2, 3});
  a.measure(0, {truth});
  b.measure(0, {truth});
  c.measure(0, {truth});
  const fleet::TimeNs later = 1000 * kMs;
  EXPECT_EQ(a.take_delivered(later)[0].position, b.take_delivered(later)[0].position);
  a.measure(10 * kMs, {truth});
  c.measure(10 * kMs, {truth});
  EXPECT_NE(a.take_delivered(later)[0].position, c.take_delivered(later)[1].position);
}

TEST(MotionCapture, RejectsBadParameters) {
  MotionCaptureParams params;
  params.rate_hz = 0.0;
  EXPECT_THROW(MotionCapture(params, 0, 1), std::invalid_argument);
  params.rate_hz = 100.0;
  params.latency = -1;
  EXPECT_THROW(MotionCapture(params, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim
