// The server plans a mixed fleet as mixed (issue 32): each robot's own radius, speed, kind and
// height from the fleet file reach the planner's problem, the goals' checks and the hold plan.
#include <gtest/gtest.h>

#include "planner/io/instance_json.hpp"
#include "server/goal_feasibility.hpp"
#include "server/hold_plan.hpp"
#include "server/planning_problem.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::RobotKind;

// A 6 x 6 x 3 m fleet of a large multirotor, a small one and a ground robot (0.2 m by default).
planner::Instance mixed_fleet() {
  planner::Instance fleet = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 3));
  fleet.step_duration = 0.2;
  fleet.obstacles.push_back(planner::CylinderObstacle{planner::Vec2(3, 3), 0.2, 0, 3});
  planner::AgentTask large{"large", Vec3(1, 1, 1.5), Vec3(1, 1, 1.5)};
  large.radius = 0.3;
  large.max_speed = 0.7;
  planner::AgentTask small{"small", Vec3(2, 1, 1.5), Vec3(2, 1, 1.5)};
  small.radius = 0.1;
  small.max_speed = 1.2;
  planner::AgentTask rover{"rover", Vec3(4, 1, 0.2), Vec3(4, 1, 0.2)};
  rover.radius = 0.25;
  rover.kind = RobotKind::ground;
  rover.height = 0.4;
  rover.max_speed = 0.5;
  fleet.agents = {large, small, rover};
  return fleet;
}

server::PlanningSnapshot snapshot_of(const std::vector<std::pair<std::string, Vec3>>& robots) {
  server::PlanningSnapshot snapshot;
  std::int64_t goal_id = 1;
  for (const auto& [id, at] : robots) snapshot.robots.push_back({id, at, at, goal_id++});
  return snapshot;
}

TEST(MixedFleetServer, ThePlanningProblemCarriesEachRobotsOwnBody) {
  const planner::Instance fleet = mixed_fleet();
  // In the snapshot's order, not the file's; "stranger" is not in the file. The rover reports a
  // little off its plane (tracking error): it is planned on it.
  const auto snapshot = snapshot_of({{"rover", Vec3(4, 2, 0.203)},
                                     {"stranger", Vec3(5, 5, 1)},
                                     {"large", Vec3(1, 2, 1.5)},
                                     {"small", Vec3(2, 2, 1.5)}});
  planner::Instance problem = server::planning_problem(fleet, snapshot, {});
  ASSERT_EQ(problem.agents.size(), 4u);
  EXPECT_EQ(problem.agents[0].id, "rover");
  EXPECT_EQ(problem.kind_of(0), RobotKind::ground);
  EXPECT_EQ(problem.agents[0].start, Vec3(4, 2, 0.2));
  EXPECT_EQ(problem.agents[0].goal, Vec3(4, 2, 0.2));
  EXPECT_DOUBLE_EQ(problem.radius_of(0), 0.25);
  EXPECT_DOUBLE_EQ(problem.body_of(0).height, 0.4);
  EXPECT_NEAR(problem.step_of(0), 0.5 * 0.2, 1e-12);
  EXPECT_EQ(problem.kind_of(1), RobotKind::multirotor);  // the defaults
  EXPECT_DOUBLE_EQ(problem.radius_of(1), 0.2);
  EXPECT_DOUBLE_EQ(problem.step_of(1), 0.2);
  EXPECT_DOUBLE_EQ(problem.radius_of(2), 0.3);
  EXPECT_NEAR(problem.step_of(2), 0.7 * 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(problem.radius_of(3), 0.1);
  EXPECT_NEAR(problem.step_of(3), 1.2 * 0.2, 1e-12);
  EXPECT_TRUE(problem.mixed());
  // The margin grows every robot, each from its own radius.
  server::add_robot_margin(problem, 0.05);
  EXPECT_NEAR(problem.radius_of(0), 0.30, 1e-12);
  EXPECT_NEAR(problem.radius_of(1), 0.25, 1e-12);
  EXPECT_NEAR(problem.radius_of(2), 0.35, 1e-12);
  EXPECT_NEAR(problem.radius_of(3), 0.15, 1e-12);
}

// Goals that keep their bodies apart, but only just: the margin shrinks to what they allow.
TEST(MixedFleetServer, TheMarginShrinksToWhatEachPairsBodiesAllow) {
  const planner::Instance fleet = mixed_fleet();
  const auto margin_for = [&](const server::PlanningSnapshot& snapshot) {
    planner::Instance problem = server::planning_problem(fleet, snapshot, {});
    return server::add_usable_margin(problem, 0.05);
  };
  // Large and small 0.42 m apart: 0.02 m to spare between r 0.3 + 0.1, 0.01 m each.
  EXPECT_NEAR(margin_for(snapshot_of({{"large", Vec3(1, 1, 1.5)}, {"small", Vec3(1.42, 1, 1.5)}})),
              0.01, 1e-5);
  // The small one right above the rover, 0.04 m higher than its top (0.4) and its radius.
  EXPECT_NEAR(margin_for(snapshot_of({{"rover", Vec3(4, 1, 0.2)}, {"small", Vec3(4, 1, 0.54)}})),
              0.04, 1e-5);
  EXPECT_NEAR(margin_for(snapshot_of({{"rover", Vec3(4, 1, 0.2)}, {"small", Vec3(2, 1, 0.54)}})),
              0.05, 1e-9);
}

TEST(MixedFleetServer, AGoalIsJudgedByItsOwnRobotsBody) {
  const planner::Instance fleet = mixed_fleet();
  const server::GoalFeasibility feasibility(fleet);
  const auto check = [&](const std::vector<server::FleetModel::GoalRequest>& goals) {
    return feasibility.check(goals, {}, {});
  };
  // 0.25 m from the pole's surface: the small robot fits there, the large one does not.
  const Vec3 by_the_pole(3.45, 3, 1.5);
  EXPECT_FALSE(check({{"small", by_the_pole}}));
  const auto large = check({{"large", by_the_pole}});
  ASSERT_TRUE(large);
  EXPECT_EQ(large->field, "goals[0].position");
  EXPECT_NE(large->message.find("within the robot radius 0.3"), std::string::npos)
      << large->message;
  // Near a wall: 0.15 m from it suits the small robot only.
  EXPECT_FALSE(check({{"small", Vec3(0.15, 5, 1.5)}}));
  EXPECT_TRUE(check({{"large", Vec3(0.15, 5, 1.5)}}));
  // Large and small need 0.4 m between their goals; two small ones 0.2 m.
  EXPECT_TRUE(check({{"large", Vec3(1, 5, 1.5)}, {"small", Vec3(1.35, 5, 1.5)}}));
  EXPECT_FALSE(check({{"large", Vec3(1, 5, 1.5)}, {"small", Vec3(1.41, 5, 1.5)}}));
  // A multirotor over the ground robot: above its top (0.4) plus its radius only.
  const auto under = check({{"rover", Vec3(4, 1, 0.2)}, {"small", Vec3(4, 1, 0.45)}});
  ASSERT_TRUE(under);
  EXPECT_EQ(under->field, "goals[1].position");
  EXPECT_NE(under->message.find("rover"), std::string::npos) << under->message;
  EXPECT_FALSE(check({{"rover", Vec3(4, 1, 0.2)}, {"small", Vec3(4, 1, 0.55)}}));
  // A ground robot's z is its plane's, not shrunk by its radius, and no other.
  EXPECT_FALSE(check({{"rover", Vec3(4, 1, 0.2)}}));
  const auto lifted = check({{"rover", Vec3(4, 1, 0.5)}});
  ASSERT_TRUE(lifted);
  EXPECT_NE(lifted->message.find("position[2]"), std::string::npos) << lifted->message;
  EXPECT_NE(lifted->message.find("rover"), std::string::npos) << lifted->message;
  // Beside a goal already pursued: the message names that robot's goal.
  server::Goal pursued;
  pursued.id = 7;
  pursued.robot = "large";
  pursued.position = Vec3(1, 3, 1.5);
  const auto beside = feasibility.check({{"small", Vec3(1.3, 3, 1.5)}}, {pursued}, {});
  ASSERT_TRUE(beside);
  EXPECT_NE(beside->message.find("large's goal 7"), std::string::npos) << beside->message;
}

TEST(MixedFleetServer, HoldingLandsEachMultirotorToItsOwnRadiusAndLeavesGroundRobots) {
  const planner::Instance fleet = mixed_fleet();
  const auto snapshot = snapshot_of(
      {{"large", Vec3(1, 1, 1.5)}, {"small", Vec3(2, 1, 1.5)}, {"rover", Vec3(4, 1, 0.2)}});
  const server::FleetPlan plan = server::hold_plan(fleet, snapshot, true);
  ASSERT_EQ(plan.paths.size(), 3u);
  EXPECT_NEAR(plan.paths[0].back().z(), 0.3, 1e-9);
  EXPECT_NEAR(plan.paths[1].back().z(), 0.1, 1e-9);
  EXPECT_NEAR(plan.paths[2].back().z(), 0.2, 1e-9);  // on the floor already
  // Each descends at its own step: the small one's is 0.24 m, the large one's 0.14 m.
  EXPECT_NEAR(plan.paths[1][0].z() - plan.paths[1][1].z(), 0.24, 1e-9);
  EXPECT_NEAR(plan.paths[0][0].z() - plan.paths[0][1].z(), 0.14, 1e-9);
}

}  // namespace
}  // namespace lf::test
