// Hold points: where robots without a task wait gives way to other robots' goals, so that a
// drifted idle robot can never make every replan fail (issue: a fleet stuck for good after goals
// on a tight grid).
#include "planner/hold_points.hpp"

#include <gtest/gtest.h>

#include "planner/replan.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::ClearanceField;
using planner::CylinderObstacle;
using planner::PlanStatus;
using planner::Vec2;

Instance arena() {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.obstacles.push_back(CylinderObstacle{Vec2(3, 3), 0.2, 0, 2});
  return instance;
}

double nearest_other_goal(const Instance& instance, int agent) {
  double nearest = 1e9;
  for (int j = 0; j < static_cast<int>(instance.agents.size()); ++j)
    if (j != agent)
      nearest = std::min(nearest, (instance.agents[j].goal - instance.agents[agent].goal).norm());
  return nearest;
}

TEST(HoldPoints, AnIdleRobotNextToAnotherRobotsGoalGivesWayAndThatGoalStays) {
  Instance instance = arena();
  const Vec3 idle(1.0, 3.2, 1.0), goal(0.63, 3.2, 1.0);  // 0.37 m apart, 2r = 0.4
  instance.agents.push_back({"idle", idle, idle, true});
  instance.agents.push_back({"busy", Vec3(5, 5, 1), goal});
  const planner::AgentClasses classes(instance);
  const auto moved = planner::place_hold_points(instance, classes);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].agent, 0);
  EXPECT_EQ(instance.agents[1].goal, goal);
  EXPECT_GE(nearest_other_goal(instance, 0), 0.4);
  EXPECT_LE(moved[0].distance(), 0.1 + 1e-9);  // the nearest ring suffices
  EXPECT_TRUE(classes.field(0).position_valid(instance.agents[0].goal));
}

TEST(HoldPoints, HoldPointsThatFitStayAndOfTwoTouchingOnlyOneMoves) {
  Instance instance = arena();
  const Vec3 a(1.0, 1.0, 1.0), b(1.38, 1.0, 1.0), far(4.0, 1.0, 1.0);
  instance.agents.push_back({"a", a, a, true});
  instance.agents.push_back({"b", b, b, true});
  instance.agents.push_back({"far", far, far, true});
  const planner::AgentClasses classes(instance);
  const auto moved = planner::place_hold_points(instance, classes);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].agent, 1);
  EXPECT_EQ(instance.agents[0].goal, a);
  EXPECT_EQ(instance.agents[2].goal, far);
  EXPECT_GE((instance.agents[1].goal - a).norm(), 0.4);
}

TEST(HoldPoints, AHoldPointWithinTheRadiusOfAnObstacleMovesOutOfIt) {
  Instance instance = arena();
  const Vec3 sunk(3.3, 3.0, 1.0);  // 0.1 m from the pole's surface, r = 0.2
  instance.agents.push_back({"sunk", sunk, sunk, true});
  const planner::AgentClasses classes(instance);
  ASSERT_FALSE(classes.field(0).position_valid(sunk));
  planner::place_hold_points(instance, classes);
  EXPECT_TRUE(classes.field(0).position_valid(instance.agents[0].goal));
  EXPECT_GT(instance.agents[0].goal.x(), 3.3);  // outwards, in sight of where it was
}

TEST(HoldPoints, GoalsOfRobotsWithATaskNeverMove) {
  Instance instance = arena();
  instance.agents.push_back({"a", Vec3(1, 1, 1), Vec3(2.0, 2.0, 1)});
  instance.agents.push_back({"b", Vec3(1, 2, 1), Vec3(2.3, 2.0, 1)});  // too close, but not ours
  const Instance before = instance;
  EXPECT_TRUE(planner::place_hold_points(instance, planner::AgentClasses(instance)).empty());
  EXPECT_EQ(instance.agents[0].goal, before.agents[0].goal);
  EXPECT_EQ(instance.agents[1].goal, before.agents[1].goal);
}

// The failure seen on the arena16 grid: a robot that reached its goal drifted to 0.37 m from a
// neighbour's goal. Without hold points every replan was refused ("goals closer than 2 *
// agent_radius"); now the plan is solved, the neighbour reaches its goal and the idle robot ends
// 2r from it.
TEST(HoldPoints, AReplanWithADriftedIdleRobotBesideAGoalIsSolved) {
  Instance instance = arena();
  const Vec3 idle(1.0, 3.2, 1.0);
  instance.agents.push_back({"cf13", idle, idle, true});
  instance.agents.push_back({"cf05", Vec3(0.63, 4.5, 1.0), Vec3(0.63, 3.2, 1.0)});
  instance.agents.push_back({"cf01", Vec3(5, 5, 1), Vec3(1, 1, 1)});
  planner::ReplanRequest request;
  request.instance = instance;
  request.options.seed = 1;
  request.options.time_limit = std::chrono::milliseconds(300);
  const planner::ReplanResult result = planner::replan(request);
  ASSERT_EQ(result.plan.status, PlanStatus::solved) << result.plan.message;
  ASSERT_EQ(result.held.size(), 1u);
  EXPECT_EQ(result.held[0].agent, 0);
  const Instance planned = planner::planned_instance(request, result);
  EXPECT_GE((planned.agents[0].goal - planned.agents[1].goal).norm(), 0.4);
  const auto report = planner::validate_solution(planned, result.plan.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
  EXPECT_LE((result.plan.paths[1].back() - Vec3(0.63, 3.2, 1.0)).norm(), 1e-9);
}

}  // namespace
}  // namespace lf::test
