// The replan API of the feedback loop: start repair, reuse of the previous plan (with goal
// changes and new obstacles), fallback, and reproducibility; every result checked by the validator.
#include "planner/replan.hpp"

#include <gtest/gtest.h>

#include <random>

#include "planner/io/instance_json.hpp"
#include "planner/metrics.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::PlanStatus;
using planner::ReplanRequest;
using planner::ReplanResult;

ReplanRequest request_for(const Instance& instance, int limit_ms = 300) {
  ReplanRequest request;
  request.instance = instance;
  request.options.seed = 3;
  request.options.time_limit = std::chrono::milliseconds(limit_ms);
  return request;
}

// Valid for the instance as planned: from the starts the paths begin at (repaired or reused).
void expect_valid_from_own_starts(const Instance& instance, const ReplanResult& result) {
  ASSERT_EQ(result.plan.status, PlanStatus::solved) << result.plan.message;
  Instance planned = instance;
  for (std::size_t i = 0; i < planned.agents.size(); ++i) {
    planned.agents[i].start = result.plan.paths[i].front();
  }
  const auto report = planner::validate_solution(planned, result.plan.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
}

std::vector<planner::Path> first_plan(const Instance& instance) {
  const ReplanResult result = planner::replan(request_for(instance));
  EXPECT_EQ(result.plan.status, PlanStatus::solved);
  return result.plan.paths;
}

// Where the robots are at step k of a plan, off by up to `noise` metres.
Instance robots_at_step(const Instance& instance, const std::vector<planner::Path>& plan,
                        std::size_t k, double noise) {
  Instance now = instance;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> jitter(-noise, noise);
  for (std::size_t i = 0; i < now.agents.size(); ++i) {
    now.agents[i].start = plan[i][std::min(k, plan[i].size() - 1)] +
                          Vec3(jitter(rng), jitter(rng), jitter(rng)) / std::sqrt(3.0);
  }
  return now;
}

TEST(StartRepair, SeparatesTouchingRobotsAndFreesOneInAnObstaclesClearance) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.obstacles.push_back(CylinderObstacle{Vec2(3, 3), 0.2, 0, 2});
  instance.agents.push_back({"a", Vec3(1.0, 1.0, 1), Vec3(5, 5, 1)});
  instance.agents.push_back({"b", Vec3(1.3, 1.0, 1), Vec3(5, 1, 1)});   // 0.3 m from a
  instance.agents.push_back({"c", Vec3(3.35, 3.0, 1), Vec3(1, 5, 1)});  // 0.15 m from the pole
  const ReplanResult result = planner::replan(request_for(instance));
  expect_valid_from_own_starts(instance, result);
  EXPECT_FALSE(result.repairs.empty());
  for (const auto& moved : result.repairs) {
    EXPECT_LE(moved.distance(), 0.25 + 1e-9);
    EXPECT_EQ(result.plan.paths[moved.agent].front(), moved.to);
  }
  const bool c_moved = std::any_of(result.repairs.begin(), result.repairs.end(),
                                   [](const auto& m) { return m.agent == 2; });
  EXPECT_TRUE(c_moved);
}

// Idle robots are told to hold where they are (goal = start, AgentTask::hold). One that drifted
// below the floor margin, and two that drifted into each other, stay where their starts are
// repaired to instead of making the whole fleet's problem invalid.
TEST(StartRepair, AnIdleRobotsGoalFollowsItsRepairedStart) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  const Vec3 sunk(1.0, 1.0, 0.19);  // 1 cm below the workspace shrunk by r = 0.2
  const Vec3 near(4.0, 4.0, 1.0), nearer(4.3, 4.0, 1.0);  // 0.3 m apart, 2r = 0.4
  instance.agents.push_back({"sunk", sunk, sunk, true});
  instance.agents.push_back({"near", near, near, true});
  instance.agents.push_back({"nearer", nearer, nearer, true});
  instance.agents.push_back({"busy", Vec3(1, 5, 1), Vec3(5, 1, 1)});
  const ReplanResult result = planner::replan(request_for(instance));
  ASSERT_EQ(result.plan.status, PlanStatus::solved) << result.plan.message;
  EXPECT_GE(result.plan.paths[0].front().z(), 0.2 - 1e-9);
  EXPECT_GE((result.plan.paths[1].back() - result.plan.paths[2].back()).norm(), 0.4 - 1e-9);
  for (int i = 0; i < 3; ++i) {  // each ends where its repaired start is
    EXPECT_LE((result.plan.paths[i].back() - result.plan.paths[i].front()).norm(),
              instance.target_radius)
        << instance.agents[i].id;
  }
  EXPECT_LE((result.plan.paths[3].back() - Vec3(5, 1, 1)).norm(), instance.target_radius);
}

// A robot blown or drifted far out of the workspace (here 1.5 m above its top, farther than any
// repair reaches) is planned from the nearest point inside, rather than failing the whole fleet.
TEST(StartRepair, ARobotFarOutsideTheWorkspaceIsPlannedFromTheNearestPointInside) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  const Vec3 above(3.0, 3.0, 3.5), wide(-1.0, 5.0, 1.0);
  instance.agents.push_back({"above", above, Vec3(5, 5, 1)});
  instance.agents.push_back({"wide", wide, wide, true});  // idle: holds where it is brought
  instance.agents.push_back({"busy", Vec3(1, 1, 1), Vec3(5, 1, 1)});
  const ReplanResult result = planner::replan(request_for(instance));
  Instance held_where_brought = instance;
  held_where_brought.agents[1].goal = Vec3(0.2, 5.0, 1.0);
  expect_valid_from_own_starts(held_where_brought, result);
  EXPECT_LE((result.plan.paths[0].front() - Vec3(3.0, 3.0, 1.8)).norm(), 1e-6);
  EXPECT_LE((result.plan.paths[1].front() - Vec3(0.2, 5.0, 1.0)).norm(), 1e-6);
  EXPECT_LE((result.plan.paths[1].back() - result.plan.paths[1].front()).norm(),
            instance.target_radius);
  EXPECT_EQ(result.repairs.size(), 2u);
}

TEST(StartRepair, RefusesWhenNoFeasibleStartIsNearEnough) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.obstacles.push_back(BoxObstacle{Vec3(2, 2, 0), Vec3(4, 4, 2)});
  instance.agents.push_back({"buried", Vec3(3, 3, 1), Vec3(5, 5, 1)});
  const ReplanResult result = planner::replan(request_for(instance));
  EXPECT_EQ(result.plan.status, PlanStatus::invalid);
  EXPECT_NE(result.plan.message.find("agent buried"), std::string::npos) << result.plan.message;
}

TEST(Reuse, RobotsOnTheirPlanKeepIt) {
  const Instance instance = random_arena(16, 21);
  const auto previous = first_plan(instance);
  ReplanRequest request = request_for(robots_at_step(instance, previous, 5, 0.02));
  request.previous = previous;
  const ReplanResult result = planner::replan(request);
  expect_valid_from_own_starts(instance, result);
  EXPECT_TRUE(result.reused);
  EXPECT_EQ(result.reused_from_step, 5);
  EXPECT_LE(result.reuse_deviation, 0.02 + 1e-9);
  EXPECT_TRUE(result.replanned.empty());
  int kept_cost = 0;
  for (const auto& path : previous) kept_cost += std::max(planner::path_cost(path) - 5, 0);
  EXPECT_LE(planner::sum_of_costs(result.plan.paths), kept_cost);
}

TEST(Reuse, ChangedGoalsGetNewPathsAndTheRestIsKept) {
  Instance instance = random_arena(16, 22);
  const auto previous = first_plan(instance);
  Instance now = robots_at_step(instance, previous, 4, 0.01);
  now.agents[3].goal = instance.agents[3].start;  // send one robot back where it came from
  ReplanRequest request = request_for(now);
  request.previous = previous;
  request.options.anytime = false;  // so the kept paths are seen as they were kept
  const ReplanResult result = planner::replan(request);
  expect_valid_from_own_starts(now, result);
  ASSERT_TRUE(result.reused);
  EXPECT_EQ(result.replanned, std::vector<int>{3});
  for (std::size_t i = 0; i < previous.size(); ++i) {
    if (i == 3) continue;
    EXPECT_EQ(result.plan.paths[i].front(), previous[i][4]);
  }
}

TEST(Reuse, AnObstacleAcrossAKeptPathForcesThatPathAnew) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  for (int i = 0; i < 4; ++i) {
    instance.agents.push_back({agent_name(i), Vec3(0.6, 1 + i, 1), Vec3(5.4, 1 + i, 1)});
  }
  const auto previous = first_plan(instance);
  Instance now = robots_at_step(instance, previous, 2, 0.0);
  now.obstacles.push_back(planner::SphereObstacle{Vec3(3, 2, 1), 0.3});  // on agent 1's line
  ReplanRequest request = request_for(now);
  request.previous = previous;
  const ReplanResult result = planner::replan(request);
  expect_valid_from_own_starts(now, result);
  EXPECT_TRUE(result.reused);
  EXPECT_NE(std::find(result.replanned.begin(), result.replanned.end(), 1), result.replanned.end());
}

TEST(Reuse, RobotsOffTheirPlanArePlannedAfresh) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  for (int i = 0; i < 4; ++i) {
    instance.agents.push_back({agent_name(i), Vec3(0.6, 1 + i, 1), Vec3(5.4, 1 + i, 1)});
  }
  const auto previous = first_plan(instance);
  ReplanRequest request = request_for(robots_at_step(instance, previous, 3, 0.0));
  request.instance.agents[0].start += Vec3(0, -0.3, 0);  // far beyond the reuse threshold
  request.previous = previous;
  const ReplanResult result = planner::replan(request);
  EXPECT_FALSE(result.reused);
  expect_valid_from_own_starts(request.instance, result);
  EXPECT_EQ(result.plan.paths[0].front(), request.instance.agents[0].start);
}

TEST(Replan, SameRequestGivesTheSamePlan) {
  const Instance instance = random_arena(16, 24);
  ReplanRequest request = request_for(instance, 5000);
  request.options.max_refine_iterations = 40;
  const ReplanResult a = planner::replan(request);
  const ReplanResult b = planner::replan(request);
  ASSERT_EQ(a.plan.status, PlanStatus::solved);
  EXPECT_EQ(a.plan.paths, b.plan.paths);
}

// A problem the server recorded (16 robots, 4 people with their still copies): two people walking
// at robots that cannot all get away from where the committed plan leaves them, a dead end no
// single robot's trap test shows. Enumerating its constraints had held the search there until
// the deadline, or until they ran out at about 1.7 s: unsolved. A node whose successor fails now
// goes below the others (Lacam::set_aside), and the search solves it in 10-20 ms here.
TEST(Replan, ADeadEndBelowTheRootDoesNotHoldTheSearch) {
  const Instance instance =
      planner::read_instance_file(std::string(LF_SOURCE_DIR) + "/tests/data/crowd_dead_end.json");
  ASSERT_EQ(instance.agents.size(), 16u);
  ASSERT_EQ(instance.moving_obstacles.size(), 8u);
  ReplanRequest request = request_for(instance, 2500);
  request.max_repair = 0.75;        // as lf-server replans
  request.options.anytime = false;  // the first solution is the point
  const ReplanResult result = planner::replan(request);
  ASSERT_EQ(result.plan.status, PlanStatus::solved) << result.plan.message;
  const auto report =
      planner::validate_solution(planner::planned_instance(request, result), result.plan.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
}

}  // namespace
}  // namespace lf::test
