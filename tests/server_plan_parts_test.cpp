// The planning loop's parts on their own: reading a dispatched plan, holding, the committed
// prefix and the fallback, each against what it must give for a plan made by hand.
#include <gtest/gtest.h>

#include "planner/step_dynamics.hpp"
#include "server/fallback_plan.hpp"
#include "server/fleet_plan.hpp"
#include "server/hold_plan.hpp"
#include "server/plan_commitment.hpp"

namespace lf::server {
namespace {

using planner::Path;
using planner::Vec3;

// A 10 x 10 x 3 m world, 0.2 s steps of at most 0.2 m, 2 m/s^2.
planner::Instance open_world() {
  planner::Instance world;
  world.workspace = {Vec3(0, 0, 0), Vec3(10, 10, 3)};
  world.agent_radius = 0.2;
  world.target_radius = 0.05;
  world.step_duration = 0.2;
  world.travel_distance = 0.2;
  world.max_acceleration = 2.0;
  return world;
}

// One robot on a straight line along x at 1 m/s from (1, 5, 1), t0 = 10 s.
FleetPlan straight_plan() {
  FleetPlan plan;
  plan.t0_ms = 10'000;
  plan.dt = 0.2;
  plan.robots = {"r1"};
  Path path;
  for (int k = 0; k <= 20; ++k) path.push_back(Vec3(1 + 0.2 * k, 5, 1));
  plan.paths = {path};
  plan.start_velocities = {Vec3(1, 0, 0)};
  return plan;
}

PlanningSnapshot snapshot_at(TimeMs t, const Vec3& position, const Vec3& velocity) {
  PlanningSnapshot snapshot;
  snapshot.taken_ms = t;
  snapshot.robots.push_back({"r1", position, position, std::nullopt, velocity});
  return snapshot;
}

TEST(FleetPlan, ReadsPositionsVelocitiesAndWhatIsLeft) {
  const FleetPlan plan = straight_plan();
  EXPECT_TRUE(covers(plan, snapshot_at(10'000, Vec3(1, 5, 1), Vec3::Zero())));
  PlanningSnapshot other = snapshot_at(10'000, Vec3(1, 5, 1), Vec3::Zero());
  other.robots[0].id = "r2";
  EXPECT_FALSE(covers(plan, other));
  EXPECT_EQ(step_at(plan, 10'000 + 450), 2u);
  EXPECT_EQ(step_at(plan, 9'000), 0u);
  EXPECT_NEAR((position_on(plan.paths[0], 2.5) - Vec3(1.5, 5, 1)).norm(), 0, 1e-12);
  EXPECT_EQ(position_on(plan.paths[0], 99), plan.paths[0].back());
  EXPECT_EQ(suffix_from(plan.paths[0], 18).size(), 3u);
  EXPECT_EQ(suffix_from(plan.paths[0], 40), Path{plan.paths[0].back()});
  EXPECT_EQ(steps_between(plan.paths[0], 19, 22).size(), 4u);
  EXPECT_NEAR((velocity_into(plan, 0, 0) - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((velocity_into(plan, 0, 5) - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(velocity_into(plan, 0, 25), Vec3::Zero());  // resting after the end
}

TEST(HoldPlan, BrakesWithinTheLimitThenHoldsOrLands) {
  const planner::Instance world = open_world();
  const planner::StepDynamics dynamics = planner::StepDynamics::of(world);
  for (const bool land : {false, true}) {
    const FleetPlan hold = hold_plan(world, snapshot_at(5'000, Vec3(3, 3, 2), Vec3(1, 0, 0)), land);
    ASSERT_EQ(hold.paths.size(), 1u);
    const Path& path = hold.paths[0];
    EXPECT_EQ(hold.origin, land ? "land" : "hold");
    EXPECT_EQ(hold.t0_ms, 5'000);
    Vec3 previous = dynamics.previous_of(path[0], Vec3(1, 0, 0), hold.dt);
    // The braking within the limit (a landing then descends a step at a time, as before).
    for (std::size_t k = 1; k < path.size() && !land; ++k) {
      EXPECT_TRUE(dynamics.feasible(previous, path[k - 1], path[k])) << "step " << k;
      previous = path[k - 1];
    }
    EXPECT_GT(path.back().x(), 3.1);  // it could not stop at once
    EXPECT_NEAR(path.back().z(), land ? world.agent_radius : 2.0, 1e-9);
  }
}

TEST(PlanCommitment, KeepsTheStepsDueBeforeTheTakeoverAndJoinsThereOnTime) {
  const planner::Instance world = open_world();
  const FleetPlan current = straight_plan();
  // 0.45 s in, on the plan, a new plan taking over 0.3 s later.
  const PlanningSnapshot on = snapshot_at(10'450, Vec3(1.45, 5, 1), Vec3(1, 0, 0));
  const auto commitment = commit_to(current, world, on, 10'750);
  ASSERT_TRUE(commitment.has_value());
  EXPECT_EQ(commitment->from, 2u);
  EXPECT_EQ(commitment->until, 4u);
  EXPECT_EQ(commitment->t0_ms, 10'400);
  EXPECT_EQ(takeover_time(*commitment, world.step_duration), 10'800);
  EXPECT_NEAR((commitment->remainder[0].front() - Vec3(1.8, 5, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((commitment->until_velocity[0] - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  FleetPlan next;
  next.paths = {Path{Vec3(1.8, 5, 1), Vec3(2.0, 5, 1)}};
  join_after(*commitment, next);
  EXPECT_EQ(next.t0_ms, 10'400);
  ASSERT_EQ(next.paths[0].size(), 4u);  // 1.4, 1.6, then the new 1.8, 2.0
  EXPECT_NEAR(next.paths[0][0].x(), 1.4, 1e-12);
  // Off the plan by more than the tolerance: it brakes from where it is.
  const PlanningSnapshot off = snapshot_at(10'450, Vec3(1.45, 5.5, 1), Vec3(1, 0, 0));
  const auto braking = commit_to(current, world, off, 10'750);
  ASSERT_TRUE(braking.has_value());
  EXPECT_NEAR((braking->flown[0].front() - Vec3(1.45, 5.5, 1)).norm(), 0, 1e-12);
  EXPECT_LT(braking->until_velocity[0].norm(), 1.0);
  // Before the plan begins, or for other robots: none.
  EXPECT_FALSE(commit_to(current, world, snapshot_at(9'000, Vec3(1, 5, 1), Vec3::Zero()), 9'300));
}

TEST(FallbackPlan, KeepsACurrentPlanThatIsStillClearElseHolds) {
  planner::Instance world = open_world();
  world.max_acceleration = 0;  // kinematic: the hand-made plan stops at once at its end
  const FleetPlan current = straight_plan();
  planner::Instance problem = world;
  planner::AgentTask robot;
  robot.id = "r1";
  robot.start = Vec3(1.45, 5, 1);
  robot.goal = Vec3(5, 5, 1);
  problem.agents.push_back(robot);
  planner::ReplanResult failed;
  failed.plan.status = planner::PlanStatus::timeout;
  failed.plan.message = "no plan in time";
  const PlanningSnapshot snapshot = snapshot_at(10'450, Vec3(1.45, 5, 1), Vec3(1, 0, 0));
  const FleetPlan kept = fallback_plan(current, world, problem, snapshot, failed);
  EXPECT_EQ(kept.origin, "kept");
  EXPECT_EQ(kept.t0_ms, 10'400);
  EXPECT_EQ(kept.status, planner::PlanStatus::timeout);
  EXPECT_EQ(kept.message, "no plan in time");
  EXPECT_EQ(remainder_of(current, snapshot)[0].front(), current.paths[0][2]);
  // A pole on the rest of the plan: it is no longer clear, so the robot holds.
  problem.obstacles.push_back(planner::CylinderObstacle{planner::Vec2(3, 5), 0.3, 0, 3});
  const FleetPlan held = fallback_plan(current, world, problem, snapshot, failed);
  EXPECT_EQ(held.origin, "hold");
  EXPECT_EQ(held.message, "no plan in time");
}

}  // namespace
}  // namespace lf::server
