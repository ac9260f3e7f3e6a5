// The planner against the independent validator on random and adversarial instance families,
// plus its library guarantees: determinism, re-entrancy, deadlines and clear refusals.
#include "planner/planner.hpp"

#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "planner/metrics.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::PlannerOptions;
using planner::PlanResult;
using planner::PlanStatus;

PlanResult plan_with(const Instance& instance, std::uint64_t seed = 0, int limit_ms = 5000) {
  PlannerOptions options;
  options.seed = seed;
  options.time_limit = std::chrono::milliseconds(limit_ms);
  return planner::plan(instance, options);
}

void expect_valid_solution(const Instance& instance, const PlanResult& result) {
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  const auto report = planner::validate_solution(instance, result.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
  EXPECT_GE(planner::sum_of_costs(result.paths), planner::sum_of_costs_lower_bound(instance));
}

class RandomArena : public ::testing::TestWithParam<int> {};

TEST_P(RandomArena, SolutionsPassTheValidator) {
  const int seed = GetParam();
  const Instance instance = random_arena(8 + 8 * (seed % 4), seed);
  const PlanResult result = plan_with(instance, seed);
  if (result.status == PlanStatus::invalid) {
    // Random poles can seal a start or goal in a pocket; the refusal must name the agent.
    EXPECT_NE(result.message.find("agent a"), std::string::npos) << result.message;
    return;
  }
  expect_valid_solution(instance, result);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomArena, ::testing::Range(0, 12));

class RandomPlanar : public ::testing::TestWithParam<int> {};

TEST_P(RandomPlanar, SolutionsStayInThePlaneAndPassTheValidator) {
  const int seed = GetParam();
  const Instance instance = random_planar(6 + 4 * (seed % 3), seed);
  const PlanResult result = plan_with(instance, seed);
  expect_valid_solution(instance, result);
  for (const auto& path : result.paths) {
    for (const auto& p : path) ASSERT_EQ(p.z(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomPlanar, ::testing::Range(0, 6));

TEST(Planner, CrossesAnOctoMapWallThroughItsDoor) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.octomap = wall_with_door_map(2.5, 3.5);
  for (int i = 0; i < 6; ++i) {
    const double y = 1.0 + 0.8 * i, z = i % 2 ? 0.6 : 1.4;
    instance.agents.push_back({agent_name(i), Vec3(1.0, y, z), Vec3(5.0, 6.0 - y, z)});
  }
  expect_valid_solution(instance, plan_with(instance));
}

TEST(Planner, NarrowPassageIsTakenOneAgentAtATime) {
  // A planar wall at x = 3 with a gap of 0.5 m: room for one robot of diameter 0.4 at a time.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 4, 0));
  instance.obstacles.push_back(BoxObstacle{Vec3(2.9, 0, -1), Vec3(3.1, 1.75, 1)});
  instance.obstacles.push_back(BoxObstacle{Vec3(2.9, 2.25, -1), Vec3(3.1, 4, 1)});
  for (int i = 0; i < 3; ++i) {
    instance.agents.push_back(
        {std::string("l").append(std::to_string(i)), Vec3(1.0, 1.0 + i, 0), Vec3(5.0, 1.0 + i, 0)});
    instance.agents.push_back(
        {std::string("r").append(std::to_string(i)), Vec3(5.6, 1.0 + i, 0), Vec3(0.6, 1.0 + i, 0)});
  }
  const PlanResult result = plan_with(instance, 1, 10000);
  expect_valid_solution(instance, result);
}

TEST(Planner, TwoAgentsSwapHeadOnInACorridor) {
  // A planar corridor 1 m wide: they must sidestep each other, not pass through.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(5, 1, 0));
  instance.agents.push_back({"east", Vec3(0.5, 0.5, 0), Vec3(4.5, 0.5, 0)});
  instance.agents.push_back({"west", Vec3(4.5, 0.5, 0), Vec3(0.5, 0.5, 0)});
  expect_valid_solution(instance, plan_with(instance));
}

TEST(Planner, RingOfAgentsSwapsToOppositeSides) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * M_PI * i / n;
    const Vec3 offset(2.3 * std::cos(angle), 2.3 * std::sin(angle), 0);
    instance.agents.push_back({agent_name(i), Vec3(3, 3, 1) + offset, Vec3(3, 3, 1) - offset});
  }
  expect_valid_solution(instance, plan_with(instance));
}

TEST(Planner, AgentsAlreadyAtTheirGoalsStay) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(4, 4, 2));
  instance.agents.push_back({"a", Vec3(1, 1, 1), Vec3(1, 1, 1)});
  instance.agents.push_back({"b", Vec3(2, 2, 1), Vec3(2.05, 2, 1)});
  const PlanResult result = plan_with(instance);
  expect_valid_solution(instance, result);
  EXPECT_EQ(planner::sum_of_costs(result.paths), 0);
}

TEST(Planner, SameSeedGivesTheSamePaths) {
  const Instance instance = random_arena(24, 3);
  const PlanResult first = plan_with(instance, 7);
  const PlanResult second = plan_with(instance, 7);
  ASSERT_EQ(first.status, PlanStatus::solved);
  EXPECT_EQ(first.paths, second.paths);
  EXPECT_EQ(first.high_level_nodes, second.high_level_nodes);
}

TEST(Planner, ConcurrentCallsMatchSequentialOnes) {
  const Instance a = random_arena(24, 5), b = random_planar(10, 6);
  const PlanResult alone_a = plan_with(a, 1), alone_b = plan_with(b, 2);
  auto together_a = std::async(std::launch::async, [&] { return plan_with(a, 1); });
  auto together_b = std::async(std::launch::async, [&] { return plan_with(b, 2); });
  EXPECT_EQ(together_a.get().paths, alone_a.paths);
  EXPECT_EQ(together_b.get().paths, alone_b.paths);
}

PlanResult plan_anytime(const Instance& instance, std::uint64_t seed, int limit_ms,
                        int iterations = 0) {
  PlannerOptions options;
  options.seed = seed;
  options.time_limit = std::chrono::milliseconds(limit_ms);
  options.anytime = true;
  options.max_refine_iterations = iterations;
  return planner::plan(instance, options);
}

TEST(Anytime, RefinementOnlyImprovesAndStaysValid) {
  for (int seed = 0; seed < 3; ++seed) {
    const Instance instance = random_arena(24, 40 + seed);
    const PlanResult result = plan_anytime(instance, seed, 150);
    expect_valid_solution(instance, result);
    ASSERT_FALSE(result.cost_trace.empty());
    EXPECT_EQ(result.cost_trace.front().sum_of_costs, result.initial_sum_of_costs);
    for (std::size_t k = 1; k < result.cost_trace.size(); ++k) {
      EXPECT_LT(result.cost_trace[k].sum_of_costs, result.cost_trace[k - 1].sum_of_costs);
    }
    EXPECT_EQ(result.cost_trace.back().sum_of_costs, planner::sum_of_costs(result.paths));
    EXPECT_GT(result.refine_iterations, 0);
  }
}

TEST(Anytime, RefinesPlanarFleetsAndMapsToo) {
  const Instance planar = random_planar(12, 8);
  expect_valid_solution(planar, plan_anytime(planar, 1, 100));
  Instance mapped = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  mapped.octomap = wall_with_door_map(2.5, 3.5);
  for (int i = 0; i < 6; ++i) {
    mapped.agents.push_back(
        {agent_name(i), Vec3(1.0, 1.0 + 0.8 * i, 1), Vec3(5.0, 5.0 - 0.8 * i, 1)});
  }
  expect_valid_solution(mapped, plan_anytime(mapped, 2, 150));
}

TEST(Anytime, GainsOnCongestedArenas) {
  // Averaged over instances so that one lucky or unlucky run cannot decide it.
  int first = 0, refined = 0;
  for (int seed = 0; seed < 4; ++seed) {
    const Instance instance = random_arena(32, 60 + seed);
    const PlanResult result = plan_anytime(instance, seed, 5000, 150);
    ASSERT_EQ(result.status, PlanStatus::solved);
    first += result.initial_sum_of_costs;
    refined += planner::sum_of_costs(result.paths);
  }
  EXPECT_LT(refined, first * 0.97);
}

TEST(Anytime, FixedIterationCountIsDeterministicForASeed) {
  const Instance instance = random_arena(20, 77);
  const PlanResult a = plan_anytime(instance, 5, 10000, 60);
  const PlanResult b = plan_anytime(instance, 5, 10000, 60);
  ASSERT_EQ(a.status, PlanStatus::solved);
  EXPECT_EQ(a.refine_iterations, 60);
  EXPECT_EQ(a.paths, b.paths);
}

TEST(Planner, GivesUpAtItsDeadline) {
  // 400 agents in a small arena cannot be solved in 30 ms (preprocessing alone takes longer).
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(8, 8, 2), 0.1, 0.1, 0.05);
  add_random_agents(instance, 400, 11);
  const PlanResult result = plan_with(instance, 0, 30);
  EXPECT_EQ(result.status, PlanStatus::timeout);
  EXPECT_TRUE(result.paths.empty());
  EXPECT_LT(result.elapsed_ms, 30 + 500);  // generous: this checks that it stops, not how fast
}

TEST(Planner, RefusesAGoalSealedOffFromItsStart) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  // A closed box cell around (4.5, 4.5).
  instance.obstacles.push_back(BoxObstacle{Vec3(3.8, 3.8, 0), Vec3(5.2, 3.9, 2)});
  instance.obstacles.push_back(BoxObstacle{Vec3(3.8, 5.1, 0), Vec3(5.2, 5.2, 2)});
  instance.obstacles.push_back(BoxObstacle{Vec3(3.8, 3.8, 0), Vec3(3.9, 5.2, 2)});
  instance.obstacles.push_back(BoxObstacle{Vec3(5.1, 3.8, 0), Vec3(5.2, 5.2, 2)});
  instance.agents.push_back({"free", Vec3(1, 1, 1), Vec3(2, 2, 1)});
  instance.agents.push_back({"sealed", Vec3(1, 5, 1), Vec3(4.5, 4.5, 1)});
  const PlanResult result = plan_with(instance);
  EXPECT_EQ(result.status, PlanStatus::invalid);
  EXPECT_NE(result.message.find("agent sealed"), std::string::npos) << result.message;
}

TEST(Planner, RefusesAStartInsideAnObstacle) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.obstacles.push_back(CylinderObstacle{Vec2(2, 2), 0.3, 0, 2});
  instance.agents.push_back({"stuck", Vec3(2.1, 2, 1), Vec3(5, 5, 1)});
  const PlanResult result = plan_with(instance);
  EXPECT_EQ(result.status, PlanStatus::invalid);
  EXPECT_NE(result.message.find("agent stuck"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("start"), std::string::npos) << result.message;
}

TEST(Planner, RefusesStartsCloserThanTwoRadii) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"one", Vec3(1, 1, 1), Vec3(5, 5, 1)});
  instance.agents.push_back({"two", Vec3(1.3, 1, 1), Vec3(5, 1, 1)});
  const PlanResult result = plan_with(instance);
  EXPECT_EQ(result.status, PlanStatus::invalid);
  EXPECT_NE(result.message.find("one and two"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace lf::test
