// LaCAM's search options on their own: Monte-Carlo successor generation and branch and bound by a
// cost bound, on seeded arenas checked by the independent validator.
#include "planner/lacam.hpp"

#include <gtest/gtest.h>

#include "planner/metrics.hpp"
#include "planner/planning_context.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::Clock;
using planner::Lacam;
using planner::LacamOptions;
using planner::Path;

std::vector<Path> as_paths(const std::vector<std::vector<Vec3>>& configs) {
  std::vector<Path> paths(configs.front().size());
  for (const auto& config : configs)
    for (std::size_t i = 0; i < config.size(); ++i) paths[i].push_back(config[i]);
  return paths;
}

struct Searched {
  std::optional<std::vector<Path>> paths;
  planner::LacamStats stats;
};

Searched search(const Instance& instance, std::uint64_t seed, LacamOptions options,
                std::chrono::milliseconds limit = std::chrono::seconds(5)) {
  planner::PlanningContext context(instance, planner::PlannerOptions{});
  EXPECT_FALSE(context.prepare_agents(Clock::time_point::max()).has_value());
  Lacam lacam(instance, *context.successors, seed, 0.05, options);
  const auto configs = lacam.solve(Clock::now() + limit);
  Searched result{std::nullopt, lacam.stats()};
  if (configs) result.paths = as_paths(*configs);
  return result;
}

TEST(Lacam, MonteCarloSuccessorsSolveValidlyAndRepeatForASeed) {
  const Instance instance = random_arena(24, 7);
  const LacamOptions monte_carlo{.monte_carlo_samples = 4};
  const Searched first = search(instance, 3, monte_carlo);
  ASSERT_TRUE(first.paths.has_value());
  const auto report = planner::validate_solution(instance, *first.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
  const Searched again = search(instance, 3, monte_carlo);
  ASSERT_TRUE(again.paths.has_value());
  EXPECT_EQ(*first.paths, *again.paths);
}

TEST(Lacam, ACostBoundPrunesEverySolutionThatCannotBeatIt) {
  const Instance instance = random_arena(16, 11);
  // Nothing costs less than the lower bound: a bound there leaves nothing to find.
  const int lower_bound = planner::sum_of_costs_lower_bound(instance);
  const Searched bounded =
      search(instance, 1, {.cost_bound = lower_bound}, std::chrono::milliseconds(300));
  EXPECT_FALSE(bounded.paths.has_value());
  EXPECT_GT(bounded.stats.pruned, 0u);
  // A loose bound prunes nothing that matters: the search still solves.
  const Searched loose = search(instance, 1, {.cost_bound = 100 * lower_bound + 100});
  ASSERT_TRUE(loose.paths.has_value());
  EXPECT_LT(planner::sum_of_costs(*loose.paths), 100 * lower_bound + 100);
}

}  // namespace
}  // namespace lf::test
