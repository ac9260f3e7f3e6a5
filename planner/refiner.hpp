// Anytime refinement of a solution until a deadline: large neighbourhood search (Li et al.,
// "Anytime Multi-Agent Path Finding via Large Neighborhood Search", IJCAI 2021, as LaCAM3 uses it)
// and path smoothing (Geraerts and Overmars 2007, as in LF's section "Anytime Refinement").
#pragma once

#include <chrono>
#include <functional>
#include <random>
#include <vector>

#include "planner/clearance_field.hpp"
#include "planner/successor_cache.hpp"
#include "planner/trajectory_table.hpp"

namespace lf::planner {

struct RefineStats {
  int iterations = 0;
  int improvements = 0;
};

class Refiner {
 public:
  // Each agent's field and dynamics are its class's, from the successors' classes.
  Refiner(const Instance& instance, SuccessorCache& successors, std::uint64_t seed);

  // Returns paths at least as good (sum of costs) as the given ones, all of one length, after the
  // deadline or max_iterations (if positive); calls on_improvement(sum_of_costs) on each gain.
  std::vector<Path> refine(std::vector<Path> paths, std::chrono::steady_clock::time_point deadline,
                           int max_iterations, const std::function<void(int)>& on_improvement);
  const RefineStats& stats() const { return stats_; }

 private:
  std::vector<int> choose_neighbourhood(const TrajectoryTable& table);
  std::vector<int> agents_near(int agent, const TrajectoryTable& table, std::size_t size);
  bool replan_neighbourhood(TrajectoryTable& table, const std::vector<int>& agents,
                            std::chrono::steady_clock::time_point deadline);
  bool smooth_agent(TrajectoryTable& table, int agent);
  // The path resampled in steps of d after dropping some inner points.
  std::optional<Path> smoothed(const Path& path, double d);

  const Instance& instance_;
  SuccessorCache& successors_;
  std::mt19937_64 rng_;
  std::vector<int> lower_bounds_;
  RefineStats stats_;
};

}  // namespace lf::planner
