// Goals a moving obstacle will pass over are replaced, for one plan, by a clear spot nearby.
#include "planner/goal_refuge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planner/clearance_field.hpp"
#include "planner/moving_obstacles.hpp"
#include "planner/replan.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::MovingObstacle;

// A person walking along y = 3 towards +x at 0.8 m/s, from x = 1.
MovingObstacle walker_along_y3() {
  MovingObstacle moving;
  moving.id = "walker";
  moving.shape = CylinderObstacle{Vec2(1, 3), 0.3, 0, 1.8};
  moving.velocity = Vec3(0.8, 0, 0);
  return moving;
}

Instance crossing_instance() {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"waiting", Vec3(3, 3, 1), Vec3(3, 3, 1)});  // on the line, at goal
  instance.agents.push_back({"aside", Vec3(3, 5, 1), Vec3(4, 5, 1)});    // far off the line
  instance.moving_obstacles.push_back(walker_along_y3());
  return instance;
}

double distance_to_line(const Vec3& p) {
  return std::abs(p.y() - 3);
}

TEST(GoalRefuge, AGoalOnAPersonsLineMovesToTheNearestClearSpotAndOthersKeepTheirs) {
  Instance instance = crossing_instance();
  const planner::AgentClasses classes(instance);
  const auto refuges = planner::move_goals_out_of_the_way(instance, classes);
  ASSERT_EQ(refuges.size(), 1u);
  EXPECT_EQ(refuges[0].agent, "waiting");
  EXPECT_EQ(refuges[0].goal, Vec3(3, 3, 1));
  const Vec3& refuge = refuges[0].refuge;
  EXPECT_EQ(instance.agents[0].goal, refuge);
  EXPECT_EQ(instance.agents[1].goal, Vec3(4, 5, 1));
  // Off the line by the walker's reach (0.3 + 0.2), but not much further: the nearest ring.
  EXPECT_GE(distance_to_line(refuge), 0.5);
  EXPECT_LE((refuge - Vec3(3, 3, 1)).norm(), 0.5 + 0.1 + 1e-9);
  EXPECT_NEAR(refuge.z(), 1, 1e-12);
  const planner::MovingObstacles moving(instance);
  EXPECT_TRUE(moving.rest_clear(0, refuge, 0));
  EXPECT_FALSE(moving.rest_clear(0, Vec3(3, 3, 1), 0));
}

// The robot is north of the walker's line, its goal on it. The nearest spot clear to rest at is in
// the walker's wake, west of it, but getting there in a straight line crosses the walker: the
// refuge is on the robot's own side, reached by a straight move clear of the walker.
TEST(GoalRefuge, ARefugeInThePersonsWakeBeyondTheirLineGivesWayToOneOnTheRobotsSide) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  const Vec3 start(3, 3.7, 1);
  instance.agents.push_back({"north", start, Vec3(3, 3, 1)});
  MovingObstacle walker = walker_along_y3();
  walker.shape = CylinderObstacle{Vec2(2.6, 3), 0.3, 0, 1.8};
  instance.moving_obstacles.push_back(walker);
  const planner::AgentClasses classes(instance);
  const auto refuges = planner::move_goals_out_of_the_way(instance, classes);
  ASSERT_EQ(refuges.size(), 1u);
  const Vec3 refuge = refuges[0].refuge;
  EXPECT_GE(refuge.y() - 3, 0.5 - 1e-9);  // north of the line by the walker's reach
  const planner::MovingObstacles moving(instance);
  EXPECT_TRUE(moving.rest_clear(0, refuge, 0));
  const double length = (refuge - start).norm();
  const int steps = static_cast<int>(std::ceil(length / instance.travel_distance));
  for (int k = 0; k < steps; ++k) {
    const Vec3 from = start + (refuge - start) * (k * 0.2 / length);
    const Vec3 to = k + 1 == steps ? refuge : start + (refuge - start) * ((k + 1) * 0.2 / length);
    EXPECT_TRUE(moving.move_clear(0, from, to, k)) << "step " << k;
  }
  // Such a spot exists: one west of the goal, clear once the walker has passed.
  EXPECT_TRUE(moving.rest_clear(0, Vec3(2.6, 3, 1), 4));
}

// A person walking east along y = 5.45, 0.3 m from the wall y = 6 (a strip narrower than a robot
// beside them), who reaches the east side in 0.5 s and stops there; a robot waits at its goal in
// that strip, 2 m west of them.
Instance strip_instance() {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.prediction_horizon = 3;
  instance.agents.push_back({"by-the-wall", Vec3(3.3, 5.75, 1), Vec3(3.3, 5.75, 1)});
  MovingObstacle walker;
  walker.id = "walker";
  walker.shape = CylinderObstacle{Vec2(5.1, 5.45), 0.25, 0, 1.8};
  walker.velocity = Vec3(0.8, 0, 0);
  walker.stops_after = 0.5;
  instance.moving_obstacles.push_back(walker);
  return instance;
}

TEST(GoalRefuge, APersonStoppingAtASideWalksBackAsTheirMirrorImageInIt) {
  MovingObstacle walker = strip_instance().moving_obstacles[0];
  MovingObstacle held = walker;
  held.hedge = true;
  MovingObstacle still = walker;
  still.velocity = Vec3::Zero();
  MovingObstacle walking_on = walker;
  walking_on.stops_after = std::numeric_limits<double>::infinity();
  const auto back = planner::walking_back_from_sides({walker, held, still, walking_on});
  ASSERT_EQ(back.size(), 1u);  // hedges, still ones and those never stopping have none
  EXPECT_EQ(back[0].id, "walker (walking back)");
  const auto motion = planner::predicted_motion(back[0]);
  EXPECT_TRUE(motion.centre_at(0.5).isApprox(Vec3(5.5, 5.45, 0)));  // at the stop, when they stop
  EXPECT_TRUE(motion.centre_at(2.5).isApprox(Vec3(3.9, 5.45, 0)));  // then back at their speed
  EXPECT_FALSE(std::isfinite(back[0].stops_after));
  EXPECT_DOUBLE_EQ(motion.radius, 0.25);
}

TEST(GoalRefuge, AGoalInTheWayBackOfAPersonAtASideMovesOnlyWhenWaysBackAreJudged) {
  Instance kept = strip_instance();
  const planner::AgentClasses classes(kept);
  EXPECT_TRUE(
      planner::move_goals_out_of_the_way(kept, classes, {.walk_back_from_sides = false}).empty());

  Instance instance = strip_instance();
  const auto refuges = planner::move_goals_out_of_the_way(instance, classes);
  ASSERT_EQ(refuges.size(), 1u);
  Instance with_way_back = strip_instance();
  for (const auto& back : planner::walking_back_from_sides(with_way_back.moving_obstacles))
    with_way_back.moving_obstacles.push_back(back);
  const planner::MovingObstacles judge(with_way_back);
  EXPECT_FALSE(judge.rest_clear(0, Vec3(3.3, 5.75, 1), 0));
  EXPECT_TRUE(judge.rest_clear(0, refuges[0].refuge, 0));
}

TEST(GoalRefuge, APassedDeadlineKeepsEveryGoal) {
  Instance instance = crossing_instance();
  const planner::AgentClasses classes(instance);
  const auto passed = std::chrono::steady_clock::now() - std::chrono::milliseconds(1);
  EXPECT_TRUE(planner::move_goals_out_of_the_way(instance, classes, {}, passed).empty());
  EXPECT_EQ(instance.agents[0].goal, Vec3(3, 3, 1));
}

TEST(GoalRefuge, AGoalThePersonHasPassedBeforeTheRobotCanArriveIsKept) {
  // The walker is past x = 2 within 2 s; the robot 5 m away cannot be there before 5 s.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(8, 6, 2));
  instance.agents.push_back({"far", Vec3(7, 0.5, 1), Vec3(2, 3, 1)});
  MovingObstacle moving = walker_along_y3();
  moving.shape = CylinderObstacle{Vec2(0.5, 3), 0.3, 0, 1.8};
  instance.moving_obstacles.push_back(moving);
  const planner::AgentClasses classes(instance);
  EXPECT_TRUE(planner::move_goals_out_of_the_way(instance, classes).empty());
  EXPECT_EQ(instance.agents[0].goal, Vec3(2, 3, 1));
}

TEST(GoalRefuge, ARefugeKeepsTwoRadiiFromEveryOtherGoal) {
  Instance instance = crossing_instance();
  // Another robot's goal where the nearest refuge on the robot's side would be.
  instance.agents.push_back({"neighbour", Vec3(1, 5.5, 1), Vec3(3, 3.6, 1)});
  instance.agents[0].start = Vec3(3, 3.05, 1);
  const planner::AgentClasses classes(instance);
  const auto refuges = planner::move_goals_out_of_the_way(instance, classes);
  ASSERT_FALSE(refuges.empty());
  for (const auto& refuge : refuges) {
    for (const auto& agent : instance.agents) {
      if (agent.id != refuge.agent) {
        EXPECT_GE((agent.goal - refuge.refuge).norm(), 0.4);
      }
    }
  }
}

TEST(GoalRefuge, ReplanEndsAtTheRefugeClearOfThePersonAndSaysSo) {
  planner::ReplanRequest request;
  request.instance = crossing_instance();
  request.options.time_limit = std::chrono::milliseconds(300);
  const auto replanned = planner::replan(request);
  ASSERT_EQ(replanned.plan.status, planner::PlanStatus::solved) << replanned.plan.message;
  ASSERT_EQ(replanned.refuges.size(), 1u);
  const Vec3 refuge = replanned.refuges[0].refuge;
  const auto& path = replanned.plan.paths[0];
  EXPECT_LE((path.back() - refuge).norm(), request.instance.target_radius);
  // Against the whole walker and the refuge as goal the plan is valid; against the robot's own
  // goal it is not complete, which is what a caller must know.
  const Instance planned = planner::planned_instance(request, replanned);
  EXPECT_EQ(planned.agents[0].goal, refuge);
  EXPECT_TRUE(planner::validate_solution(planned, replanned.plan.paths).ok());
  EXPECT_FALSE(planner::validate_solution(request.instance, replanned.plan.paths).ok());
}

}  // namespace
}  // namespace lf::test
