// Discrete plans to continuous references: the plan path's interpolation, on-time tracking of a
// straight plan, holding at the end, and numerically continuous p, v, a at the loop rate, also
// across corners and plan switches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "control_agents/plan_path.hpp"
#include "control_agents/reference_trajectory.hpp"

namespace lf::control {
namespace {

using fleet::nanoseconds;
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

TEST(ControlPlanPath, InterpolatesLinearlyAndClampsAtTheEnds) {
  const PlanPath path(make_plan({{0, 0, 1}, {1, 0, 1}, {1, 2, 1}}, kT0, 0.5));
  EXPECT_EQ(path.end_time(), kT0 + nanoseconds(1.0));
  EXPECT_LT((path.position_at(kT0 - nanoseconds(3)) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((path.position_at(kT0 + nanoseconds(0.25)) - Eigen::Vector3d(0.5, 0, 1)).norm(), 1e-12);
  EXPECT_LT((path.position_at(kT0 + nanoseconds(0.5)) - Eigen::Vector3d(1, 0, 1)).norm(), 1e-12);
  EXPECT_LT((path.position_at(kT0 + nanoseconds(0.75)) - Eigen::Vector3d(1, 1, 1)).norm(), 1e-12);
  EXPECT_LT((path.position_at(kT0 + nanoseconds(9)) - Eigen::Vector3d(1, 2, 1)).norm(), 1e-12);
  const PlanPath single(make_plan({{3, 4, 5}}, kT0));
  EXPECT_EQ(single.end_time(), kT0);
  EXPECT_LT((single.position_at(kT0 + 5) - Eigen::Vector3d(3, 4, 5)).norm(), 1e-12);
}

TEST(ControlReference, StraightPlanIsFollowedOnTimeAndHeldAtTheEnd) {
  // 0.5 m/s along x for 4 s, starting at rest on the first waypoint.
  std::vector<Eigen::Vector3d> waypoints;
  for (int k = 0; k <= 20; ++k) waypoints.emplace_back(0.1 * k, 0, 1);
  const fleet::PlanMessage plan = make_plan(waypoints, kT0 + nanoseconds(1.0));
  ReferenceTrajectory reference;
  reference.start(kT0, waypoints.front());
  reference.follow(plan);
  const PlanPath path(plan);
  const TimeNs period = nanoseconds(0.01);
  double worst_mid_plan = 0;
  for (TimeNs t = kT0; t <= kT0 + nanoseconds(8); t += period) {
    const ReferenceState& state = reference.advance(t);
    // Once the start transient has passed, the lead cancels the filter's lag.
    if (t > kT0 + nanoseconds(2.5) && t < kT0 + nanoseconds(4.5))
      worst_mid_plan = std::max(worst_mid_plan, (state.position - path.position_at(t)).norm());
  }
  EXPECT_LT(worst_mid_plan, 1e-3);
  const ReferenceState& end = reference.current();
  EXPECT_LT((end.position - waypoints.back()).norm(), 1e-4);
  EXPECT_LT(end.velocity.norm(), 1e-3);
  EXPECT_LT(end.acceleration.norm(), 1e-2);
}

TEST(ControlReference, ContinuousAtTheLoopRateThroughCorners) {
  const fleet::PlanMessage plan = make_plan(zigzag({0, 0, 1}, 30), kT0 + nanoseconds(0.5));
  const auto run = [&](double rate) {
    ReferenceTrajectory reference;
    reference.start(kT0, plan.waypoints.front());
    reference.follow(plan);
    return max_jumps(sample(reference, kT0, kT0 + nanoseconds(8.5), nanoseconds(1 / rate)));
  };
  const Jumps at_100 = run(100), at_1000 = run(1000);
  // Bounded by speed, acceleration and jerk of a smooth reference times 10 ms.
  EXPECT_LT(at_100.position, 0.02);
  EXPECT_LT(at_100.velocity, 0.05);
  EXPECT_LT(at_100.acceleration, 0.3);
  // And continuous: the jumps shrink with the sampling period (a step would not).
  EXPECT_LT(at_1000.position, 0.15 * at_100.position);
  EXPECT_LT(at_1000.velocity, 0.15 * at_100.velocity);
  EXPECT_LT(at_1000.acceleration, 0.15 * at_100.acceleration);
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
    for (TimeNs t = kT0; t <= kT0 + nanoseconds(5); t += nanoseconds(1 / rate)) {
      if (!switched && t >= switch_time) {
        // A replanned path from 10 cm beside where the reference is, turning back (a worst case:
        // the reference must brake from 0.8 m/s and reverse).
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
  EXPECT_LT(switch_jumps_100.velocity, 0.05);
  EXPECT_LT(switch_jumps_100.acceleration, 0.6);
  EXPECT_LT(switch_jumps_1000.position, 0.15 * switch_jumps_100.position);
  EXPECT_LT(switch_jumps_1000.velocity, 0.15 * switch_jumps_100.velocity);
  EXPECT_LT(switch_jumps_1000.acceleration, 0.15 * switch_jumps_100.acceleration);
  // Over the whole run as well: at most 8 m/s^2 and 60 m/s^3 while reversing.
  const Jumps overall = max_jumps(at_100);
  EXPECT_LT(overall.position, 0.02);
  EXPECT_LT(overall.velocity, 0.08);
  EXPECT_LT(overall.acceleration, 0.6);
}

TEST(ControlReference, HoldHereStopsSmoothlyWhereItIs) {
  const fleet::PlanMessage plan = make_plan(zigzag({0, 0, 1}, 30), kT0);
  ReferenceTrajectory reference;
  reference.start(kT0, plan.waypoints.front());
  reference.follow(plan);
  reference.advance(kT0 + nanoseconds(2));
  const Eigen::Vector3d here = reference.current().position;
  reference.hold_here();
  EXPECT_FALSE(reference.following_plan());
  const std::vector<ReferenceState> samples =
      sample(reference, kT0 + nanoseconds(2.01), kT0 + nanoseconds(6), nanoseconds(0.01));
  const Jumps jumps = max_jumps(samples);
  EXPECT_LT(jumps.velocity, 0.05);
  EXPECT_LT(jumps.acceleration, 0.6);
  EXPECT_LT((samples.back().position - here).norm(), 0.6);  // stops within its braking distance
  EXPECT_LT(samples.back().velocity.norm(), 1e-3);
}

TEST(ControlReference, RestartTakesTheGivenState) {
  ReferenceTrajectory reference;
  reference.start(kT0, {1, 2, 3});
  const ReferenceState given{{0, 0, 1}, {0.5, 0, 0}, {0, 0.2, 0}};
  reference.restart(kT0 + 10, given);
  EXPECT_LT((reference.current().position - given.position).norm(), 1e-12);
  // The filter's state is the given one: advancing a little changes it only a little.
  reference.advance(kT0 + 10 + nanoseconds(0.001));
  EXPECT_LT((reference.current().position - given.position).norm(), 1e-3);
  EXPECT_LT((reference.current().velocity - given.velocity).norm(), 1e-2);
}

}  // namespace
}  // namespace lf::control
