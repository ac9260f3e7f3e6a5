// Moving obstacles: prediction along the plan's time axis, plans that dodge them (including
// robots resting on a goal a person walks over), the validator's independent check, and files.
#include "planner/moving_obstacles.hpp"

#include <gtest/gtest.h>

#include "planner/io/instance_json.hpp"
#include "planner/metrics.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::MovingObstacle;
using planner::PlanStatus;
using planner::SphereObstacle;

MovingObstacle walker(Vec2 at, Vec3 velocity, double growth = 0) {
  return {"walker", CylinderObstacle{at, 0.25, 0, 2}, velocity, growth};
}

planner::PlanResult plan_for(const Instance& instance, bool anytime = false) {
  planner::PlannerOptions options;
  options.time_limit = std::chrono::milliseconds(2000);
  options.anytime = anytime;
  options.max_refine_iterations = anytime ? 50 : 0;
  return planner::plan(instance, options);
}

TEST(MovingObstacles, PredictsAtConstantVelocityUpToTheHorizon) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2));
  instance.step_duration = 0.5;
  instance.prediction_horizon = 2.0;
  instance.moving_obstacles.push_back(
      {"ball", SphereObstacle{Vec3(1, 5, 1), 0.3}, Vec3(1, 0, 0), 0.0});
  const planner::MovingObstacles moving(instance);
  // At step 2 (1 s) the ball is at x = 2: a robot resting at x = 2 is hit, one at x = 4 is not yet.
  EXPECT_FALSE(moving.move_clear(Vec3(2, 5, 1), Vec3(2, 5, 1), 2));
  EXPECT_TRUE(moving.move_clear(Vec3(4, 5, 1), Vec3(4, 5, 1), 2));
  // Within the 2 s horizon it reaches x = 3: resting there is unsafe, at x = 4 safe; beyond the
  // horizon nothing is predicted.
  EXPECT_FALSE(moving.rest_clear(Vec3(3, 5, 1), 0));
  EXPECT_TRUE(moving.rest_clear(Vec3(4, 5, 1), 0));
  EXPECT_TRUE(moving.move_clear(Vec3(3, 5, 1), Vec3(3, 5, 1), 4));
}

TEST(MovingObstacles, UncertaintyInflatesTheRadiusAlongThePlan) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2));
  instance.step_duration = 1.0;
  instance.moving_obstacles.push_back(walker(Vec2(5, 5), Vec3::Zero(), 0.1));
  const planner::MovingObstacles moving(instance);
  const Vec3 near(5.75, 5, 1);                     // 0.5 from the walker's surface at first
  EXPECT_TRUE(moving.move_clear(near, near, 0));   // radius 0.35 by the end of step 0
  EXPECT_FALSE(moving.move_clear(near, near, 4));  // 0.75 by the end of step 4
}

TEST(MovingObstacles, PlansDodgeAWalkerCrossingTheirWay) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  for (int i = 0; i < 4; ++i) {
    instance.agents.push_back({agent_name(i), Vec3(0.6, 1.5 + i, 1), Vec3(5.4, 1.5 + i, 1)});
  }
  instance.moving_obstacles.push_back(walker(Vec2(3, 0.3), Vec3(0, 0.8, 0)));
  const auto result = plan_for(instance);
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  const auto report = planner::validate_solution(instance, result.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
  // The same plan is not valid once the walker is ignored by the planner: it matters here.
  Instance ignoring = instance;
  ignoring.moving_obstacles.clear();
  EXPECT_FALSE(planner::validate_solution(instance, plan_for(ignoring).paths).ok());
}

TEST(MovingObstacles, RobotsStepOffAGoalSomeoneWillWalkOver) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"sitter", Vec3(3, 3, 1), Vec3(3, 3, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 0.5), Vec3(0, 1.0, 0)));
  instance.prediction_horizon = 6.0;  // long enough to pass the goal and leave it again
  const auto result = plan_for(instance);
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  EXPECT_TRUE(planner::validate_solution(instance, result.paths).ok());
  EXPECT_GT(planner::sum_of_costs(result.paths), 0);  // it had to move away and come back
}

TEST(MovingObstacles, AStartInsideAWalkersClearanceIsRefusedByPlanAndRepairedByReplan) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"bumped", Vec3(3, 3.3, 1), Vec3(5, 5, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 3), Vec3(0, -0.5, 0)));
  const auto refused = plan_for(instance);
  EXPECT_EQ(refused.status, PlanStatus::invalid);
  EXPECT_NE(refused.message.find("agent bumped"), std::string::npos) << refused.message;
  planner::ReplanRequest request;
  request.instance = instance;
  request.max_repair = 0.3;
  const auto repaired = planner::replan(request);
  ASSERT_EQ(repaired.plan.status, PlanStatus::solved) << repaired.plan.message;
  ASSERT_EQ(repaired.repairs.size(), 1u);
  Instance planned = instance;
  planned.agents[0].start = repaired.plan.paths[0].front();
  EXPECT_TRUE(planner::validate_solution(planned, repaired.plan.paths).ok());
}

TEST(MovingObstacles, RefinementAndReplanningKeepClear) {
  Instance instance = random_arena(12, 91);
  // Along y = 2.6, clear of every start of this instance.
  instance.moving_obstacles.push_back(walker(Vec2(0.3, 2.6), Vec3(0.9, 0.0, 0), 0.05));
  const auto refined = plan_for(instance, true);
  ASSERT_EQ(refined.status, PlanStatus::solved) << refined.message;
  EXPECT_TRUE(planner::validate_solution(instance, refined.paths).ok());

  planner::ReplanRequest request;
  request.instance = instance;
  request.previous = refined.paths;
  request.options.time_limit = std::chrono::milliseconds(200);
  const auto replanned = planner::replan(request);
  ASSERT_EQ(replanned.plan.status, PlanStatus::solved) << replanned.plan.message;
  EXPECT_TRUE(planner::validate_solution(instance, replanned.plan.paths).ok());
}

TEST(MovingObstacles, FilesCarryThemAndRejectMovingBoxes) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"a", Vec3(1, 1, 1), Vec3(5, 5, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 1), Vec3(0.2, 0.5, 0), 0.1));
  instance.step_duration = 0.1;
  const Instance back = planner::parse_instance(planner::instance_to_json(instance));
  ASSERT_EQ(back.moving_obstacles.size(), 1u);
  EXPECT_EQ(back.moving_obstacles[0].id, "walker");
  EXPECT_EQ(back.moving_obstacles[0].velocity, Vec3(0.2, 0.5, 0));
  EXPECT_DOUBLE_EQ(back.step_duration, 0.1);
  const std::string moving_box = R"({"workspace": {"min": [0,0,0], "max": [6,6,2]},
    "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2, "agents": [],
    "moving_obstacles": [{"id": "cart", "type": "box", "min": [1,1,0], "max": [2,2,1]}]})";
  try {
    planner::parse_instance(moving_box);
    FAIL() << "a moving box was accepted";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("moving_obstacles[0] (cart).type"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace lf::test
