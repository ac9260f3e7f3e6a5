// Discrete plans to continuous references: the plan's curve (the quadratic B-spline of its
// waypoints), followed exactly, held at the end, and continuous in position and velocity at the
// loop rate, also through corners and across plan switches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "control_agents/reference_trajectory.hpp"
#include "fleet_api/plan_path.hpp"

namespace lf::control {
namespace {

using fleet::nanoseconds;
using fleet::PlanPath;
using fleet::TimeNs;

constexpr TimeNs kT0 = 1'000'000'000'000;  // an arbitrary epoch

fleet::PlanMessage make_plan(std::vector<Eigen::Vector3d> waypoints, TimeNs t0, double dt = 0.2,
                             std::uint64_t id = 1) {
  fleet::PlanMessage plan;
  plan.robot = "cf1";
  plan.plan_id = id;
  plan.t0 = t0;
  plan.dt = dt;
  plan.waypoints = std::move(waypoints);
  return plan;
}

// A grid path with 90 degree turns every few steps, as LaCAM returns: 0.2 m per 0.2 s step.
std::vector<Eigen::Vector3d> zigzag(const Eigen::Vector3d& start, int steps) {
  std::vector<Eigen::Vector3d> waypoints{start};
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Vector3d move =
        (k / 3) % 2 == 0 ? Eigen::Vector3d(0.2, 0, 0) : Eigen::Vector3d(0, 0.2, 0.05);
    waypoints.push_back(waypoints.back() + move);
  }
  return waypoints;
}

struct Jumps {
  double position = 0, velocity = 0, acceleration = 0;
};

// The largest change of p, v and a between consecutive samples.
Jumps max_jumps(const std::vector<ReferenceState>& samples) {
  Jumps jumps;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    jumps.position =
        std::max(jumps.position, (samples[k].position - samples[k - 1].position).norm());
    jumps.velocity =
        std::max(jumps.velocity, (samples[k].velocity - samples[k - 1].velocity).norm());
    jumps.acceleration = std::max(jumps.acceleration,
                                  (samples[k].acceleration - samples[k - 1].acceleration).norm());
  }
  return jumps;
}

// Samples every `period` over [from, to]; before_sample(t) may change the target first.
std::vector<ReferenceState> sample(ReferenceTrajectory& reference, TimeNs from, TimeNs to,
                                   TimeNs period,
                                   const std::function<void(TimeNs)>& before_sample = {}) {
  std::vector<ReferenceState> samples;
  for (TimeNs t = from; t <= to; t += period) {
    if (before_sample) before_sample(t);
    samples.push_back(reference.advance(t));
  }
  return samples;
}

TEST(ControlPlanPath, IsTheQuadraticBSplineOfTheWaypoints) {
  const double dt = 0.5;
  const std::vector<Eigen::Vector3d> w{{0, 0, 1}, {1, 0, 1}, {1, 2, 1}};
  const PlanPath path(make_plan(w, kT0, dt));
  EXPECT_EQ(path.end_time(), kT0 + nanoseconds(1.0));
  EXPECT_EQ(plan_rest_time(make_plan(w, kT0, dt)), kT0 + nanoseconds(1.25));
  // Before the curve begins (half a step before t0) it waits at the first waypoint.
  EXPECT_LT((path.position_at(kT0 - nanoseconds(3)) - w[0]).norm(), 1e-12);
  // Half a step after each waypoint it is at the midpoint, at the step's velocity.
  EXPECT_LT((path.position_at(kT0 + nanoseconds(0.25)) - 0.5 * (w[0] + w[1])).norm(), 1e-9);
  EXPECT_LT((path.velocity_at(kT0 + nanoseconds(0.25)) - (w[1] - w[0]) / dt).norm(), 1e-9);
  EXPECT_LT((path.position_at(kT0 + nanoseconds(0.75)) - 0.5 * (w[1] + w[2])).norm(), 1e-9);
  // When a waypoint is due the curve is an eighth of the second difference inside it.
  const Eigen::Vector3d inside = (w[0] + 6 * w[1] + w[2]) / 8;
  EXPECT_LT((path.position_at(kT0 + nanoseconds(0.5)) - inside).norm(), 1e-9);
  EXPECT_LT(
      (path.acceleration_at(kT0 + nanoseconds(0.6)) - (w[0] - 2 * w[1] + w[2]) / (dt * dt)).norm(),
      1e-9);
  // At rest at the last waypoint after it.
  EXPECT_LT((path.position_at(kT0 + nanoseconds(9)) - w[2]).norm(), 1e-12);
  EXPECT_LT(path.velocity_at(kT0 + nanoseconds(9)).norm(), 1e-12);
  const PlanPath single(make_plan({{3, 4, 5}}, kT0));
  EXPECT_EQ(single.end_time(), kT0);
  EXPECT_LT((single.position_at(kT0 + 5) - Eigen::Vector3d(3, 4, 5)).norm(), 1e-12);
}

TEST(ControlPlanPath, BeginsHalfAStepBeforeT0AtTheStartVelocity) {
  fleet::PlanMessage plan = make_plan({{1, 0, 1}, {1.2, 0, 1}, {1.4, 0, 1}}, kT0, 0.2);
  plan.start_velocity = {1, 0, 0};
  const PlanPath path(plan);
  const TimeNs begins = kT0 - nanoseconds(0.1);
  EXPECT_LT((path.position_at(begins) - Eigen::Vector3d(0.9, 0, 1)).norm(), 1e-9);
  EXPECT_LT((path.velocity_at(begins) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-9);
  // Earlier, extrapolated at that velocity: a robot flying on meets the curve.
  EXPECT_LT((path.position_at(begins - nanoseconds(0.5)) - Eigen::Vector3d(0.4, 0, 1)).norm(),
            1e-9);
  // Steady at 1 m/s: it passes each waypoint when it is due.
  EXPECT_LT((path.position_at(kT0 + nanoseconds(0.2)) - Eigen::Vector3d(1.2, 0, 1)).norm(), 1e-9);
}

TEST(ControlReference, StraightPlanIsFollowedExactlyAndHeldAtTheEnd) {
  // 0.5 m/s along x for 4 s, starting at rest on the first waypoint.
  std::vector<Eigen::Vector3d> waypoints{{0, 0, 1}};
  for (int k = 1; k <= 20; ++k) waypoints.emplace_back(0.1 * k - 0.05, 0, 1);
  waypoints[1].x() = 0.025;  // a gentle start: 0.625 m/s^2, as a flyable plan has it
  const fleet::PlanMessage plan = make_plan(waypoints, kT0 + nanoseconds(1.0));
  ReferenceTrajectory reference;
  reference.start(kT0, waypoints.front());
  reference.follow(plan);
  const PlanPath path(plan);
  double worst = 0;
  for (TimeNs t = kT0; t <= kT0 + nanoseconds(8); t += nanoseconds(0.01)) {
    const ReferenceState& state = reference.advance(t);
    worst = std::max(worst, (state.position - path.position_at(t)).norm());
  }
  EXPECT_LT(worst, 1e-12);  // the plan itself: no lag, no rounding
  const ReferenceState& end = reference.current();
  EXPECT_LT((end.position - waypoints.back()).norm(), 1e-12);
  EXPECT_LT(end.velocity.norm(), 1e-12);
  EXPECT_LT(end.acceleration.norm(), 1e-12);
}

TEST(ControlReference, ContinuousInVelocityAtTheLoopRateThroughCorners) {
  const fleet::PlanMessage plan = make_plan(zigzag({0, 0, 1}, 30), kT0 + nanoseconds(0.5));
  const auto run = [&](double rate) {
    ReferenceTrajectory reference;
    reference.start(kT0, plan.waypoints.front());
    reference.follow(plan);
    return max_jumps(sample(reference, kT0, kT0 + nanoseconds(8.5), nanoseconds(1 / rate)));
  };
  const Jumps at_100 = run(100), at_1000 = run(1000);
  EXPECT_LT(at_100.position, 0.02);
  EXPECT_LT(at_100.velocity, 0.1);
  // Continuous: the jumps shrink with the sampling period (a step would not).
  EXPECT_LT(at_1000.position, 0.15 * at_100.position);
  EXPECT_LT(at_1000.velocity, 0.15 * at_100.velocity);
  // The acceleration is piecewise constant: the second difference over dt^2, at most
  // |(0, 0.2, 0.05) - (0.2, 0, 0)| / 0.04 = 7.1 m/s^2 at these kinematic corners.
  ReferenceTrajectory reference;
  reference.start(kT0, plan.waypoints.front());
  reference.follow(plan);
  double most = 0;
  for (const ReferenceState& state :
       sample(reference, kT0, kT0 + nanoseconds(8.5), nanoseconds(0.001)))
    most = std::max(most, state.acceleration.norm());
  EXPECT_LT(most, 7.2);
  EXPECT_GT(most, 5.0);
}

TEST(ControlReference, ContinuousAcrossAPlanSwitch) {
  const fleet::PlanMessage first = make_plan(zigzag({0, 0, 1}, 30), kT0);
  const TimeNs switch_time = kT0 + nanoseconds(2.345);
  const auto run = [&](double rate, std::size_t& switch_index) {
    ReferenceTrajectory reference;
    reference.start(kT0, first.waypoints.front());
    reference.follow(first);
    bool switched = false;
    std::vector<ReferenceState> samples;
    for (TimeNs t = kT0; t <= kT0 + nanoseconds(8); t += nanoseconds(1 / rate)) {
      if (!switched && t >= switch_time) {
        // A replanned path from 10 cm beside where the reference is, turning back (a worst case:
        // the reference must brake from 1 m/s and reverse).
        const Eigen::Vector3d from = reference.current().position + Eigen::Vector3d(0, 0.1, 0);
        std::vector<Eigen::Vector3d> waypoints;
        for (int k = 0; k <= 15; ++k)
          waypoints.push_back(from + k * Eigen::Vector3d(-0.15, 0.1, 0));
        reference.follow(make_plan(waypoints, t, 0.2, 2));
        switched = true;
        switch_index = samples.size();
      }
      samples.push_back(reference.advance(t));
    }
    return samples;
  };
  std::size_t switch_100 = 0, switch_1000 = 0;
  const std::vector<ReferenceState> at_100 = run(100, switch_100);
  const std::vector<ReferenceState> at_1000 = run(1000, switch_1000);
  ASSERT_GT(switch_100, 0u);
  const auto around_switch = [](const std::vector<ReferenceState>& samples, std::size_t index) {
    return max_jumps({samples[index - 1], samples[index], samples[index + 1]});
  };
  const Jumps switch_jumps_100 = around_switch(at_100, switch_100);
  const Jumps switch_jumps_1000 = around_switch(at_1000, switch_1000);
  EXPECT_LT(switch_jumps_100.position, 0.02);
  EXPECT_LT(switch_jumps_100.velocity, 0.1);
  EXPECT_LT(switch_jumps_1000.position, 0.15 * switch_jumps_100.position);
  EXPECT_LT(switch_jumps_1000.velocity, 0.15 * switch_jumps_100.velocity);
  // After the blend the reference is the new plan's own curve.
  const ReferenceState& end = at_100.back();
  EXPECT_LT(end.velocity.norm(), 1e-9);
}

TEST(ControlReference, HoldHereBrakesToAStopAhead) {
  const fleet::PlanMessage plan = make_plan(zigzag({0, 0, 1}, 30), kT0);
  ReferenceOptions options;
  ReferenceTrajectory reference(options);
  reference.start(kT0, plan.waypoints.front());
  reference.follow(plan);
  reference.advance(kT0 + nanoseconds(2));
  const ReferenceState before = reference.current();
  reference.hold_here();
  EXPECT_FALSE(reference.following_plan());
  const std::vector<ReferenceState> samples =
      sample(reference, kT0 + nanoseconds(2.01), kT0 + nanoseconds(8), nanoseconds(0.01));
  const Jumps jumps = max_jumps(samples);
  EXPECT_LT(jumps.velocity, 0.05);
  // Within the stopping distance at the blend's acceleration, and never back.
  const double speed = before.velocity.norm();
  const double stopping = speed * speed / (2 * options.blend_acceleration);
  EXPECT_LT((samples.back().position - before.position).norm(), 1.1 * stopping + 1e-6);
  for (const ReferenceState& state : samples)
    EXPECT_GT(state.velocity.dot(before.velocity), -0.05 * speed * speed);
  EXPECT_LT(samples.back().velocity.norm(), 1e-9);
}

TEST(ControlReference, RestartTakesTheGivenState) {
  ReferenceTrajectory reference;
  reference.start(kT0, {1, 2, 3});
  const ReferenceState given{{0, 0, 1}, {0.5, 0, 0}, {0, 0.2, 0}};
  reference.restart(kT0 + 10, given);
  EXPECT_LT((reference.current().position - given.position).norm(), 1e-12);
  // The blend starts from the given state: advancing a little changes it only a little.
  reference.advance(kT0 + 10 + nanoseconds(0.001));
  EXPECT_LT((reference.current().position - given.position).norm(), 1e-3);
  EXPECT_LT((reference.current().velocity - given.velocity).norm(), 1e-2);
}

}  // namespace
}  // namespace lf::control
