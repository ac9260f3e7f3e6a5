// Solution metrics: sum of costs, makespan and the sum-of-costs lower bound used by benchmarks.
// Costs count steps of length at most each agent's d_i, as in LF's problem definition.
#pragma once

#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

// Steps until the agent last moves: the path's length less its trailing repeats of the final point.
int path_cost(const Path& path);
int sum_of_costs(const std::vector<Path>& paths);
// Pads every path to the longest by repeating its last point (agents rest once arrived).
std::vector<Path> padded_to_common_length(std::vector<Path> paths);
int makespan(const std::vector<Path>& paths);
// ceil((|start - goal| - r_t) / d_i), never negative: no path of steps <= d_i arrives sooner.
int cost_lower_bound(const Instance& instance, std::size_t agent);
// Its sum over agents.
int sum_of_costs_lower_bound(const Instance& instance);

}  // namespace lf::planner
