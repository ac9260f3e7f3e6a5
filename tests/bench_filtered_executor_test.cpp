// lf-bench-loop's filtered executor: double integrators that track their plans through the
// control agents' safety filter. Two robots sent head-on through each other keep 2r apart, and a
// person walking into a robot holding its place finds it stepping aside in the open, and pressed
// against a wall, not moving into them (no contact at fault).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "bench/collision_monitor.hpp"
#include "bench/filtered_executor.hpp"
#include "bench/pedestrian_crowd.hpp"
#include "bench/tracking_executor.hpp"

namespace lf::bench {
namespace {

using planner::Path;
using planner::Vec3;

constexpr double kTick = 0.05;  // s: the loop benchmark at 20 Hz
constexpr double kRadius = 0.2;
// The filter's 10 ms steps let a pair close in by a few millimetres more than it allows (at the
// 8 m/s of two robots sent head-on at 4 m/s, a step is 8 cm).
constexpr double kDiscretisation = 0.007;

planner::Instance open_arena(const Vec3& size) {
  planner::Instance instance;
  instance.workspace = {Vec3::Zero(), size};
  instance.agent_radius = kRadius;
  instance.target_radius = 0.1;
  instance.travel_distance = 0.2;
  instance.step_duration = kTick;
  return instance;
}

// Straight from `from` to `to` at `step` metres per tick, ending on `to`.
Path straight(const Vec3& from, const Vec3& to, double step) {
  Path path{from};
  while ((to - path.back()).norm() > step)
    path.push_back(path.back() + (to - from).normalized() * step);
  path.push_back(to);
  return path;
}

// Runs `ticks` ticks of the executor with its people, returning the ground truth.
CollisionTally run_ticks(FilteredExecutor& executor, DispatchedPlan& plan, PedestrianCrowd& crowd,
                         CollisionMonitor& monitor, int ticks) {
  for (int tick = 1; tick <= ticks; ++tick) {
    executor.begin_tick(plan);
    for (int substep = 0; substep < executor.substeps_per_tick(); ++substep) {
      const std::vector<Vec3> before = executor.positions();
      const ExecutedStep step = executor.substep(crowd);
      crowd.advance(executor.substep_seconds(), tick, step.executed);
      monitor.check_move(tick, before, step, crowd);
    }
  }
  return monitor.tally();
}

TEST(BenchFilteredExecutor, SubStepsAtTheAgentsRate) {
  const planner::Instance arena = open_arena(Vec3(4, 4, 2));
  const std::vector<Vec3> starts{Vec3(1, 1, 1)};
  const FilteredExecutor at_20_hz(arena, {"a"}, starts, TrackingNoise{}, 1);
  EXPECT_EQ(at_20_hz.substeps_per_tick(), 5);
  EXPECT_NEAR(at_20_hz.substep_seconds(), 0.01, 1e-12);
  planner::Instance slower = arena;
  slower.step_duration = 0.1;
  EXPECT_EQ(FilteredExecutor(slower, {"a"}, starts, TrackingNoise{}, 1).substeps_per_tick(), 10);
}

// At the loop benchmark's plan speed (4 m/s at 20 Hz), straight through each other, exactly
// head-on and a little off it; without disturbance, so that the filter's model holds.
TEST(BenchFilteredExecutor, RobotsSentHeadOnThroughEachOtherKeepTwoRadiiApart) {
  for (const double offset : {0.0, 0.05}) {
    const planner::Instance arena = open_arena(Vec3(8, 4, 2));
    const Vec3 a(1, 2, 1), b(7, 2 + offset, 1);
    TrackingNoise still;
    still.sigma = 0;
    FilteredExecutor executor(arena, {"a", "b"}, {a, b}, still, 1);
    DispatchedPlan plan;
    plan.dispatch({straight(a, b, 0.2), straight(b, a, 0.2)});
    PedestrianCrowd nobody(arena.workspace, PedestrianSpec{}, 0, 1, {a, b}, kRadius);
    CollisionMonitor monitor(arena, {"a", "b"});
    const CollisionTally tally = run_ticks(executor, plan, nobody, monitor, 120);
    // The filter lets centres within its tolerance of 2r (plans are flown that close).
    const double tolerance = executor.safety_options().robot_tolerance;
    EXPECT_GE(tally.min_robot_distance, 2 * kRadius - tolerance - kDiscretisation) << offset;
    EXPECT_LT(tally.min_robot_distance, 2 * kRadius + 0.1) << offset;  // they did meet
    EXPECT_EQ(tally.robot_robot, 0) << offset;
    EXPECT_GT(
        executor.activity().adjusted + executor.activity().own_motion + executor.activity().braking,
        0)
        << offset;
  }
}

// A robot holding the point `metres_to_exit` short of where one pedestrian leaves the arena,
// on its walk, until it has left: the person walks into it.
CollisionTally person_walks_into_held_robot(double metres_to_exit) {
  const planner::Instance arena = open_arena(Vec3(6, 6, 2));
  const std::vector<Vec3> far{Vec3(-10, -10, 1)};
  PedestrianCrowd crowd(arena.workspace, PedestrianSpec{}, 1, 7, far, kRadius);
  const Pedestrian person = crowd.pedestrians()[0];
  const planner::Vec2 along = person.velocity.normalized();
  const double inside = person.remaining - crowd.spec().radius - crowd.spec().spawn_gap;
  planner::Vec2 hold2 = person.position + along * (inside - metres_to_exit);
  hold2 = hold2.cwiseMax(planner::Vec2::Constant(kRadius + 0.02))
              .cwiseMin(planner::Vec2::Constant(6 - kRadius - 0.02));
  const Vec3 hold(hold2.x(), hold2.y(), 1.0);
  FilteredExecutor executor(arena, {"r0"}, {hold}, TrackingNoise{}, 3);
  DispatchedPlan plan;
  plan.dispatch({Path{hold}});
  CollisionMonitor monitor(arena, {"r0"});
  const int ticks = static_cast<int>(person.remaining / person.velocity.norm() / kTick) - 1;
  return run_ticks(executor, plan, crowd, monitor, ticks);
}

TEST(BenchFilteredExecutor, PersonWalkingIntoAHeldRobotInTheOpenIsAvoided) {
  const CollisionTally tally = person_walks_into_held_robot(3.0);
  EXPECT_EQ(tally.robot_pedestrian_contacts, 0);
  EXPECT_GE(tally.min_pedestrian_clearance, kRadius);
  EXPECT_LT(tally.min_pedestrian_clearance, kRadius + 0.1);  // it stepped aside only just
}

TEST(BenchFilteredExecutor, PersonPressingAHeldRobotAgainstAWallIsNotItsFault) {
  const CollisionTally tally = person_walks_into_held_robot(0.25);
  EXPECT_EQ(tally.robot_pedestrian_contacts, 1);
  EXPECT_EQ(tally.robot_pedestrian_at_fault_contacts, 0);
}

}  // namespace
}  // namespace lf::bench
