// The disturbance observer: converges to a constant acceleration bias, is clipped to its maximum
// and ramped in after start.
#include <gtest/gtest.h>

#include "control_agents/disturbance_observer.hpp"

namespace lf::control {
namespace {

using fleet::nanoseconds;
using fleet::TimeNs;

constexpr TimeNs kT0 = 42'000'000'000;

// Runs v' = a_model + d for `seconds` at 100 Hz with a varying model acceleration.
void run(DisturbanceObserver& observer, const Eigen::Vector3d& disturbance, double seconds) {
  Eigen::Vector3d velocity(0.2, 0, -0.1);
  observer.start(kT0, velocity);
  const double dt = 0.01;
  for (int k = 1; k <= static_cast<int>(seconds / dt); ++k) {
    const Eigen::Vector3d model_acceleration(std::sin(0.01 * k), 0.5 * std::cos(0.02 * k), 0);
    velocity += (model_acceleration + disturbance) * dt;
    observer.update(velocity, model_acceleration, dt);
  }
}

TEST(ControlDisturbance, ConvergesToAConstantBias) {
  DisturbanceObserver observer(DisturbanceOptions{});
  const Eigen::Vector3d disturbance(0.4, -0.3, -0.8);
  run(observer, disturbance, 10);
  EXPECT_LT((observer.raw_estimate() - disturbance).norm(), 0.01);
  EXPECT_LT((observer.bias(kT0 + nanoseconds(10)) - disturbance).norm(), 0.01);
}

TEST(ControlDisturbance, IsClippedToItsMaximum) {
  DisturbanceObserver observer(DisturbanceOptions{.max_magnitude = 0.5});
  run(observer, {3, 0, -4}, 10);
  EXPECT_NEAR(observer.raw_estimate().norm(), 0.5, 1e-9);
  EXPECT_NEAR(observer.raw_estimate().normalized().dot(Eigen::Vector3d(0.6, 0, -0.8)), 1, 1e-3);
}

TEST(ControlDisturbance, RampsInAfterStart) {
  DisturbanceObserver observer(DisturbanceOptions{.ramp_time = 4});
  run(observer, {0, 0, 1}, 3);
  const Eigen::Vector3d estimate = observer.raw_estimate();
  EXPECT_LT(observer.bias(kT0).norm(), 1e-12);
  EXPECT_LT((observer.bias(kT0 + nanoseconds(1)) - 0.25 * estimate).norm(), 1e-12);
  EXPECT_LT((observer.bias(kT0 + nanoseconds(3)) - 0.75 * estimate).norm(), 1e-12);
  EXPECT_LT((observer.bias(kT0 + nanoseconds(9)) - estimate).norm(), 1e-12);
}

TEST(ControlDisturbance, DisabledOrNotStartedGivesNoCorrection) {
  DisturbanceObserver disabled(DisturbanceOptions{.enabled = false});
  run(disabled, {1, 1, 1}, 5);
  EXPECT_EQ(disabled.bias(kT0 + nanoseconds(5)), Eigen::Vector3d::Zero());
  const DisturbanceObserver idle(DisturbanceOptions{});
  EXPECT_FALSE(idle.started());
  EXPECT_EQ(idle.bias(kT0), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace lf::control
