// The closed-loop benchmark's ground truth: robot pairs judged on their moves between ticks; for
// people, each entry of a robot into a pedestrian's envelope is one contact, the robot's fault
// when the plan was moving it into the person faster than 0.1 m/s at that tick, and the tracking
// noise of a resting robot does not make it so.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "bench/collision_monitor.hpp"
#include "bench/pedestrian_crowd.hpp"
#include "bench/tracking_executor.hpp"

namespace lf::bench {
namespace {

using planner::Vec3;

constexpr double kTick = 0.1;  // s
constexpr double kRadius = 0.2;

planner::Instance arena() {
  planner::Instance instance;
  instance.workspace = {Vec3(0, 0, 0), Vec3(6, 6, 2)};
  instance.agent_radius = kRadius;
  instance.step_duration = kTick;
  return instance;
}

// One pedestrian, walked `seconds` into the arena from where it entered, far from the robot.
PedestrianCrowd crowd_walked_in(double seconds) {
  const std::vector<Vec3> far{Vec3(-10, -10, 1)};
  PedestrianCrowd crowd(arena().workspace, PedestrianSpec{}, 1, 7, far, kRadius);
  for (int tick = 1; tick * kTick <= seconds + 1e-9; ++tick) crowd.advance(kTick, tick, far);
  return crowd;
}

// A point `metres` ahead of the pedestrian along its walk, at a robot's height.
Vec3 ahead_of(const Pedestrian& person, double metres) {
  const planner::Vec2 p = person.position + person.velocity.normalized() * metres;
  return {p.x(), p.y(), 1.0};
}

// One robot's tick as the plan moved it from `from` to `to`, executed with `noise`.
ExecutedStep planned_step(const Vec3& from, const Vec3& to, const Vec3& noise = Vec3::Zero()) {
  return {{to}, {to + noise}, {from}, {}};  // commanded, executed, departed, no velocities
}

TEST(BenchCollisionMonitor, RobotDrivingIntoAStandingPersonIsAtFault) {
  const PedestrianCrowd crowd = crowd_walked_in(1.5);  // then it stands: never advanced again
  const Pedestrian& person = crowd.pedestrians()[0];
  CollisionMonitor monitor(arena(), {"r0"});
  // 1.5 m ahead of the person, driving back at it at 0.5 m/s (5 cm per tick) for 2.5 s.
  Vec3 robot = ahead_of(person, 1.5);
  const Vec3 step =
      (Vec3(person.position.x(), person.position.y(), 1.0) - robot).normalized() * (0.5 * kTick);
  for (int tick = 1; tick <= 25; ++tick) {
    const ExecutedStep executed = planned_step(robot, robot + step);
    monitor.check_move(tick, {robot}, executed, crowd);
    robot = executed.executed[0];
  }
  const CollisionTally& tally = monitor.tally();
  EXPECT_EQ(tally.robot_pedestrian_contacts, 1);
  EXPECT_EQ(tally.robot_pedestrian_at_fault_contacts, 1);
  EXPECT_EQ(tally.robot_pedestrian_breaches, 1);
  EXPECT_GT(tally.robot_pedestrian, 0);  // driven 0.25 m into it: collisions too
}

TEST(BenchCollisionMonitor, PersonWalkingIntoARestingRobotIsNotTheRobotsFault) {
  PedestrianCrowd crowd = crowd_walked_in(0.5);
  // The robot holds a point 1 m ahead of the person; its executed position jumps 3 cm to and fro
  // along the walk each tick (tracking noise), 0.6 m/s between ticks if read as motion.
  const Vec3 rest = ahead_of(crowd.pedestrians()[0], 1.0);
  const Vec3 along(crowd.pedestrians()[0].velocity.normalized().x(),
                   crowd.pedestrians()[0].velocity.normalized().y(), 0);
  CollisionMonitor monitor(arena(), {"r0"});
  Vec3 before = rest;
  for (int tick = 1; tick <= 15; ++tick) {
    const Vec3 noise = along * (tick % 2 == 0 ? 0.03 : -0.03);
    const ExecutedStep held = planned_step(rest, rest, noise);
    crowd.advance(kTick, tick, held.executed);
    monitor.check_move(tick, {before}, held, crowd);
    before = held.executed[0];
  }
  const CollisionTally& tally = monitor.tally();
  EXPECT_EQ(tally.robot_pedestrian_contacts, 1);
  EXPECT_EQ(tally.robot_pedestrian_at_fault_contacts, 0);
  EXPECT_LT(tally.min_pedestrian_clearance, kRadius);
}

TEST(BenchCollisionMonitor, RobotCaughtFromBehindWhileMovingAwayIsNotAtFault) {
  PedestrianCrowd crowd = crowd_walked_in(0.5);
  const Pedestrian& person = crowd.pedestrians()[0];
  ASSERT_GT(person.velocity.norm(), 0.45);  // it walks at 0.5-1 m/s, the robot at 0.3 m/s
  const Vec3 away = Vec3(person.velocity.x(), person.velocity.y(), 0).normalized() * (0.3 * kTick);
  Vec3 robot = ahead_of(person, 0.8);
  CollisionMonitor monitor(arena(), {"r0"});
  for (int tick = 1; tick <= 40 && monitor.tally().robot_pedestrian_contacts == 0; ++tick) {
    const ExecutedStep executed = planned_step(robot, robot + away);
    crowd.advance(kTick, tick, executed.executed);
    monitor.check_move(tick, {robot}, executed, crowd);
    robot = executed.executed[0];
  }
  EXPECT_EQ(monitor.tally().robot_pedestrian_contacts, 1);
  EXPECT_EQ(monitor.tally().robot_pedestrian_at_fault_contacts, 0);
}

// An executor that models velocities (the filtered one) is judged by them, not by the plan.
TEST(BenchCollisionMonitor, TheExecutorsVelocityJudgesTheFault) {
  for (const double speed : {0.5, 0.0}) {
    const PedestrianCrowd crowd = crowd_walked_in(1.5);
    const Pedestrian& person = crowd.pedestrians()[0];
    // Already touching it, held by the plan, but moving into it at `speed`.
    const Vec3 robot = ahead_of(person, crowd.spec().radius + 0.5 * kRadius);
    const Vec3 into = -Vec3(person.velocity.x(), person.velocity.y(), 0).normalized() * speed;
    ExecutedStep step = planned_step(robot, robot);
    step.velocities = {into};
    CollisionMonitor monitor(arena(), {"r0"});
    monitor.check_move(1, {robot}, step, crowd);
    EXPECT_EQ(monitor.tally().robot_pedestrian_contacts, 1) << speed;
    EXPECT_EQ(monitor.tally().robot_pedestrian_at_fault_contacts, speed > 0.1 ? 1 : 0) << speed;
  }
}

// Sub-steps of one tick are one move: a pair inside the collision line throughout counts once
// per tick, as the kinematic executor's single move would.
TEST(BenchCollisionMonitor, SubStepsOfOneTickCountACollisionOnce) {
  CollisionMonitor monitor(arena(), {"r0", "r1"});
  const Vec3 a(2, 2, 1), b(2.25, 2, 1);  // 0.25 m apart: below 2r - 0.1
  const PedestrianCrowd nobody(arena().workspace, PedestrianSpec{}, 0, 1, {a, b}, kRadius);
  const ExecutedStep still{{a, b}, {a, b}, {a, b}, {Vec3::Zero(), Vec3::Zero()}};
  for (int tick = 1; tick <= 2; ++tick)
    for (int substep = 0; substep < 5; ++substep) monitor.check_move(tick, {a, b}, still, nobody);
  EXPECT_EQ(monitor.tally().robot_robot, 2);
  EXPECT_EQ(monitor.tally().robot_robot_breaches, 1);
}

// Robot pairs are judged on the move between ticks (the planner's swept distance), not only at
// the ticks: two robots that swap places within one tick collide although both ends are 1 m apart.
TEST(BenchCollisionMonitor, PairsAreJudgedOnTheMoveBetweenTicks) {
  CollisionMonitor monitor(arena(), {"r0", "r1"});
  const Vec3 a(2, 2, 1), b(3, 2, 1);
  const PedestrianCrowd nobody(arena().workspace, PedestrianSpec{}, 0, 1, {a, b}, kRadius);
  const ExecutedStep swap{{b, a}, {b, a}, {a, b}, {}};
  monitor.check_move(1, {a, b}, swap, nobody);
  EXPECT_EQ(monitor.tally().robot_robot, 1);
  EXPECT_NEAR(monitor.tally().min_robot_distance, 0.0, 1e-12);
  ASSERT_EQ(monitor.tally().first_events.size(), 1u);
  EXPECT_EQ(monitor.tally().first_events[0].kind, "robot-robot");
  EXPECT_FALSE(monitor.tally().first_events[0].commanded_clear);  // the plan swapped them too

  // Side by side and parallel, the pair keeps its 1 m throughout.
  CollisionMonitor parallel(arena(), {"r0", "r1"});
  const Vec3 lift(0, 0.5, 0);
  const ExecutedStep side_by_side{{a + lift, b + lift}, {a + lift, b + lift}, {a, b}, {}};
  parallel.check_move(1, {a, b}, side_by_side, nobody);
  EXPECT_EQ(parallel.tally().robot_robot, 0);
  EXPECT_NEAR(parallel.tally().min_robot_distance, 1.0, 1e-12);
}

TEST(BenchCollisionMonitor, DirectionToThePersonIsToItsNearestPoint) {
  const PedestrianCrowd crowd = crowd_walked_in(1.5);
  const planner::Vec2 axis = crowd.pedestrians()[0].position;
  const Vec3 beside(axis.x() + 1.0, axis.y(), 1.0);
  EXPECT_NEAR((crowd.direction_to(0, beside) - Vec3(-1, 0, 0)).norm(), 0, 1e-12);
  const Vec3 above(axis.x(), axis.y(), 2.5);  // over the 2 m tall cylinder
  EXPECT_NEAR((crowd.direction_to(0, above) - Vec3(0, 0, -1)).norm(), 0, 1e-12);
  const Vec3 inside(axis.x(), axis.y() - 0.1, 1.0);
  EXPECT_NEAR((crowd.direction_to(0, inside) - Vec3(0, 1, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(crowd.direction_to(0, Vec3(axis.x(), axis.y(), 1.0)), Vec3::Zero());
}

TEST(BenchCollisionMonitor, TickMustBePositive) {
  planner::Instance bad = arena();
  bad.step_duration = 0;
  EXPECT_THROW(CollisionMonitor(bad, {"r0"}), std::invalid_argument);
}

}  // namespace
}  // namespace lf::bench
