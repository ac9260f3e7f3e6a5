// The latency predictor against the exact motion of a double integrator under the accelerations
// it was told of, and its fall-backs: no history, and a pose newer than now.
#include "control_agents/latency_predictor.hpp"

#include <gtest/gtest.h>

namespace lf::control {
namespace {

using fleet::nanoseconds;

TEST(LatencyPredictor, CarriesTheEstimateOnTheCommandedAccelerations) {
  LatencyPredictor predictor;
  const fleet::TimeNs t0 = nanoseconds(10.0);
  // 1 m/s^2 along x from t0 - 10 ms, then -2 m/s^2 along x and 1 along y from t0 + 20 ms.
  predictor.record(t0 - nanoseconds(0.01), {1, 0, 0});
  predictor.record(t0 + nanoseconds(0.02), {-2, 1, 0});
  EstimatedState measured;
  measured.position = {1, 2, 3};
  measured.velocity = {0.5, 0, 0};
  measured.acceleration = {9, 9, 9};  // the filter's own, which the history overrules
  measured.yaw = 0.3;
  const EstimatedState now = predictor.predict(measured, t0, t0 + nanoseconds(0.05));
  // 20 ms at 1 m/s^2, then 30 ms at (-2, 1).
  const double x1 = 1 + 0.5 * 0.02 + 0.5 * 1 * 0.02 * 0.02, v1 = 0.5 + 1 * 0.02;
  const Eigen::Vector3d position(x1 + v1 * 0.03 - 0.5 * 2 * 0.03 * 0.03, 2 + 0.5 * 0.03 * 0.03, 3);
  const Eigen::Vector3d velocity(v1 - 2 * 0.03, 0.03, 0);
  EXPECT_NEAR((now.position - position).norm(), 0, 1e-12);
  EXPECT_NEAR((now.velocity - velocity).norm(), 0, 1e-12);
  EXPECT_NEAR((now.acceleration - Eigen::Vector3d(-2, 1, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(now.yaw, 0.3);
}

TEST(LatencyPredictor, WithoutAHistoryTheMeasuredAccelerationStandsIn) {
  LatencyPredictor predictor;
  EstimatedState measured;
  measured.velocity = {1, 0, 0};
  measured.acceleration = {0, 2, 0};
  const fleet::TimeNs t0 = nanoseconds(5.0);
  const EstimatedState now = predictor.predict(measured, t0, t0 + nanoseconds(0.1));
  EXPECT_NEAR((now.position - Eigen::Vector3d(0.1, 0.01, 0)).norm(), 0, 1e-12);
  // A history that begins after the stamp: the measured acceleration up to its first sample.
  predictor.record(t0 + nanoseconds(0.05), {0, 0, 0});
  const EstimatedState later = predictor.predict(measured, t0, t0 + nanoseconds(0.1));
  EXPECT_NEAR((later.velocity - Eigen::Vector3d(1, 0.1, 0)).norm(), 0, 1e-12);
  // A pose not older than now is the estimate.
  EXPECT_EQ(predictor.predict(measured, t0, t0).position, measured.position);
  predictor.clear();
  EXPECT_NEAR(
      (predictor.predict(measured, t0, t0 + nanoseconds(0.1)).velocity - Eigen::Vector3d(1, 0.2, 0))
          .norm(),
      0, 1e-12);
}

TEST(LatencyPredictor, KeepsTheNewestSamplesAndIgnoresOnesThatGoBack) {
  LatencyPredictor predictor;
  for (int k = 0; k < 200; ++k) predictor.record(nanoseconds(0.01 * k), {k * 1.0, 0, 0});
  predictor.record(nanoseconds(0.5), {-100, 0, 0});  // earlier than the newest: ignored
  EstimatedState measured;
  const fleet::TimeNs stamp = nanoseconds(1.985);  // within the newest: 198 from 1.98 s on
  const EstimatedState now = predictor.predict(measured, stamp, stamp + nanoseconds(0.004));
  EXPECT_NEAR(now.velocity.x(), 198 * 0.004, 1e-9);
  EXPECT_NEAR(now.acceleration.x(), 198, 1e-12);
}

}  // namespace
}  // namespace lf::control
