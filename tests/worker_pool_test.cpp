// The worker pool (every task of a batch runs exactly once, batches repeat, calls from several
// threads take turns) and parallel refinement on it (valid, never worse than the first solution).
#include "planner/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <future>

#include "planner/metrics.hpp"
#include "planner/planner.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::WorkerPool;

TEST(WorkerPool, RunsEveryTaskOfEveryBatchOnce) {
  WorkerPool pool(2);
  for (int batch = 0; batch < 50; ++batch) {
    std::vector<std::atomic<int>> runs(7);
    std::vector<std::function<void()>> tasks;
    for (auto& count : runs) tasks.emplace_back([&count] { ++count; });
    pool.run(std::move(tasks));
    for (const auto& count : runs) ASSERT_EQ(count.load(), 1);
  }
}

TEST(WorkerPool, CallersFromSeveralThreadsTakeTurns) {
  WorkerPool pool(1);
  std::atomic<int> total{0};
  auto submit = [&] {
    for (int batch = 0; batch < 20; ++batch) {
      std::vector<std::function<void()>> tasks(3, [&] { ++total; });
      pool.run(std::move(tasks));
    }
  };
  auto other = std::async(std::launch::async, submit);
  submit();
  other.get();
  EXPECT_EQ(total.load(), 2 * 20 * 3);
}

TEST(WorkerPool, ParallelRefinementIsValidAndNeverWorse) {
  WorkerPool pool(1);
  for (int seed = 0; seed < 2; ++seed) {
    const Instance instance = random_arena(24, 120 + seed);
    planner::PlannerOptions options;
    options.seed = seed;
    options.time_limit = std::chrono::milliseconds(150);
    options.anytime = true;
    options.pool = &pool;
    const auto result = planner::plan(instance, options);
    ASSERT_EQ(result.status, planner::PlanStatus::solved);
    const auto report = planner::validate_solution(instance, result.paths);
    EXPECT_TRUE(report.ok()) << report.summary();
    EXPECT_LE(planner::sum_of_costs(result.paths), result.initial_sum_of_costs);
    EXPECT_GT(result.refine_iterations, 0);
  }
}

}  // namespace
}  // namespace lf::test
