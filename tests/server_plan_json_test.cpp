// The plan as the API gives it (get_plan and the plans stream): each robot's waypoints and the
// velocity its curve begins with, so a client can rebuild what the robot flies.
#include <gtest/gtest.h>

#include "server/planning_loop.hpp"
#include "server/record_conversions.hpp"

namespace lf::server {
namespace {

FleetPlan two_robot_plan() {
  FleetPlan plan;
  plan.plan_id = 7;
  plan.t0_ms = 1000;
  plan.robots = {"cf01", "rm01"};
  plan.paths = {{planner::Vec3(1, 1, 1), planner::Vec3(1.1, 1, 1)},
                {planner::Vec3(2, 3, 0), planner::Vec3(2, 3.2, 0)}};
  plan.start_velocities = {planner::Vec3(0.5, 0, 0), planner::Vec3(0, 1, 0)};
  plan.origin = "solved";
  return plan;
}

TEST(ServerPlanJson, EachRobotCarriesItsStartVelocity) {
  const nlohmann::ordered_json json = plan_json(two_robot_plan(), {});
  ASSERT_EQ(json["robots"].size(), 2u);
  EXPECT_EQ(json["robots"][0]["start_velocity"], nlohmann::ordered_json({0.5, 0.0, 0.0}));
  EXPECT_EQ(json["robots"][1]["start_velocity"], nlohmann::ordered_json({0.0, 1.0, 0.0}));
  const nlohmann::ordered_json only = plan_json(two_robot_plan(), {"rm01"});
  ASSERT_EQ(only["robots"].size(), 1u);
  EXPECT_EQ(only["robots"][0]["robot"], "rm01");
  EXPECT_EQ(only["robots"][0]["start_velocity"], nlohmann::ordered_json({0.0, 1.0, 0.0}));
}

TEST(ServerPlanJson, APlanWithoutVelocitiesStartsAtRest) {
  FleetPlan plan = two_robot_plan();
  plan.start_velocities.clear();
  const nlohmann::ordered_json json = plan_json(plan, {});
  EXPECT_EQ(json["robots"][1]["start_velocity"], nlohmann::ordered_json({0.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace lf::server
