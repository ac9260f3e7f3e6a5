// lf-bench-loop's executors, judged by lf-sim's ground truth on their moves. The filtered one:
// double integrators that track their plans through the control agents' safety filter. Two
// robots sent head-on through each other keep 2r apart, and a person walking into a robot holding
// its place finds it backing away in the open, and pressed against a wall, not moving into them
// (no contact at fault). The kinematic one gives the plan's motion as the robots' velocity, so
// that its tracking noise does not make a resting robot look as if it moved into a person.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "base/fleet_time.hpp"
#include "bench/filtered_executor.hpp"
#include "bench/tracking_executor.hpp"
#include "sim_fleet/collision_monitor.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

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

std::vector<sim::MonitoredRobot> robots(const std::vector<std::string>& ids) {
  std::vector<sim::MonitoredRobot> monitored;
  for (const std::string& id : ids) monitored.push_back({id, kRadius});
  return monitored;
}

std::vector<std::string> ids_of(const std::vector<sim::ScriptedObstacle>& people) {
  std::vector<std::string> ids;
  for (const auto& person : people) ids.push_back(person.spec().id);
  return ids;
}

// One moves observation as the loop makes it: the sub-step's moves, the people at its end.
void observe(sim::CollisionMonitor& monitor, double elapsed, const std::vector<Vec3>& before,
             const ExecutedStep& step, const std::vector<sim::ScriptedObstacle>& people) {
  std::vector<sim::MovingShape> shapes;
  for (const auto& person : people) shapes.push_back(person.shape_at(elapsed));
  monitor.observe_moves(base::nanoseconds(elapsed),
                        {before, step.executed, step.velocities, step.commanded}, shapes);
}

// Runs `ticks` ticks of the executor with its people, returning the ground truth.
sim::MonitorSummary run_ticks(FilteredExecutor& executor, DispatchedPlan& plan,
                              const std::vector<sim::ScriptedObstacle>& people,
                              sim::CollisionMonitor& monitor, int ticks) {
  for (int tick = 1; tick <= ticks; ++tick) {
    executor.begin_tick(plan);
    for (int substep = 0; substep < executor.substeps_per_tick(); ++substep) {
      const std::vector<Vec3> before = executor.positions();
      const double start = (tick - 1) * kTick + substep * executor.substep_seconds();
      const ExecutedStep step = executor.substep(people, start);
      observe(monitor, start + executor.substep_seconds(), before, step, people);
    }
  }
  return monitor.summary();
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
    sim::CollisionMonitor monitor(robots({"a", "b"}), arena.obstacles, {});
    const sim::MonitorSummary truth = run_ticks(executor, plan, {}, monitor, 120);
    // The filter lets centres within its tolerance of 2r (plans are flown that close).
    const double tolerance = executor.safety_options().robot_tolerance;
    EXPECT_GE(truth.min_robot_distance, 2 * kRadius - tolerance - kDiscretisation) << offset;
    EXPECT_LT(truth.min_robot_distance, 2 * kRadius + 0.1) << offset;  // they did meet
    EXPECT_EQ(truth.robot_robot_collisions, 0) << offset;
    EXPECT_GT(
        executor.activity().adjusted + executor.activity().own_motion + executor.activity().braking,
        0)
        << offset;
  }
}

// A person walking at 0.8 m/s along y = 3 from x = 0.5 to the wall at x = 6 (its surface
// touches the wall there), into a robot holding (hold_x, 3, 1), for `seconds`.
sim::MonitorSummary person_walks_into_held_robot(double hold_x, double seconds) {
  const planner::Instance arena = open_arena(Vec3(6, 6, 2));
  sim::ScriptedObstacleSpec walker;
  walker.id = "p0";
  walker.radius = 0.25;
  walker.z_min = 0;
  walker.z_max = 1.8;
  walker.waypoints = {Vec3(0.5, 3, 0), Vec3(6 - walker.radius, 3, 0)};
  walker.speed = 0.8;
  const std::vector<sim::ScriptedObstacle> people{sim::ScriptedObstacle(walker)};
  const Vec3 hold(hold_x, 3, 1);
  FilteredExecutor executor(arena, {"r0"}, {hold}, TrackingNoise{}, 3);
  DispatchedPlan plan;
  plan.dispatch({Path{hold}});
  sim::CollisionMonitor monitor(robots({"r0"}), arena.obstacles, ids_of(people));
  return run_ticks(executor, plan, people, monitor, static_cast<int>(seconds / kTick));
}

// Until the person is 1.75 m from the wall (4.7 s): the robot backs away ahead of them.
TEST(BenchFilteredExecutor, PersonWalkingIntoAHeldRobotInTheOpenIsAvoided) {
  const sim::MonitorSummary truth = person_walks_into_held_robot(3.0, 4.7);
  EXPECT_EQ(truth.robot_moving_contacts, 0);
  EXPECT_GE(truth.min_moving_distance, kRadius);
  EXPECT_LT(truth.min_moving_distance, kRadius + 0.1);  // it kept away only just
}

// Held against the wall, the robot cannot back away: the person reaches it, not its fault.
TEST(BenchFilteredExecutor, PersonPressingAHeldRobotAgainstAWallIsNotItsFault) {
  const sim::MonitorSummary truth = person_walks_into_held_robot(6 - kRadius - 0.02, 6.8);
  EXPECT_EQ(truth.robot_moving_contacts, 1);
  EXPECT_EQ(truth.robot_moving_at_fault_contacts, 0);
}

// The kinematic executor's velocities are the plan's motion over the tick, whatever its noise.
TEST(BenchKinematicExecutor, VelocityIsThePlansMotionNotTheTrackingNoise) {
  const Vec3 start(1, 1, 1);
  TrackingExecutor executor(TrackingNoise{}, kTick, 5);
  DispatchedPlan plan;
  plan.dispatch({straight(start, Vec3(3, 1, 1), 0.2)});
  std::vector<Vec3> positions{start};
  for (int tick = 1; tick <= 3; ++tick) {
    const ExecutedStep step = executor.execute(plan, positions);
    ASSERT_EQ(step.velocities.size(), 1u);
    EXPECT_NEAR((step.velocities[0] - Vec3(0.2 / kTick, 0, 0)).norm(), 0, 1e-9) << tick;
    EXPECT_GT((step.executed[0] - step.commanded[0]).norm(), 0) << tick;  // it had noise
    positions = step.executed;
  }
  // Holding its place without a plan, a robot is at rest however its noise jumps.
  DispatchedPlan none;
  const ExecutedStep held = executor.execute(none, positions);
  EXPECT_EQ(held.velocities[0], Vec3::Zero());
  EXPECT_THROW(TrackingExecutor(TrackingNoise{}, 0, 1), std::invalid_argument);
}

// A person walking into a robot that holds its point under the kinematic executor's noise is the
// person's doing: the plan does not move the robot, though its executed positions jump 2 cm.
TEST(BenchKinematicExecutor, PersonWalkingIntoARestingNoisyRobotIsNotItsFault) {
  const planner::Instance arena = open_arena(Vec3(6, 6, 2));
  sim::ScriptedObstacleSpec walker;
  walker.id = "p0";
  walker.waypoints = {Vec3(0.5, 3, 0), Vec3(5.5, 3, 0)};
  walker.speed = 0.8;
  const std::vector<sim::ScriptedObstacle> people{sim::ScriptedObstacle(walker)};
  const Vec3 hold(3, 3, 1);
  TrackingExecutor executor(TrackingNoise{}, kTick, 9);
  DispatchedPlan plan;
  plan.dispatch({Path{hold}});
  sim::CollisionMonitor monitor(robots({"r0"}), arena.obstacles, ids_of(people));
  std::vector<Vec3> positions{hold};
  for (int tick = 1; tick <= 60; ++tick) {  // 3 s: the person reaches the robot after 2.5 s
    const ExecutedStep step = executor.execute(plan, positions);
    observe(monitor, tick * kTick, positions, step, people);
    positions = step.executed;
  }
  EXPECT_EQ(monitor.summary().robot_moving_contacts, 1);
  EXPECT_EQ(monitor.summary().robot_moving_at_fault_contacts, 0);
  ASSERT_FALSE(monitor.events().empty());  // a collision too, its commanded distance recorded
  EXPECT_TRUE(monitor.events().front().commanded_distance.has_value());
}

}  // namespace
}  // namespace lf::bench
