#include "planner/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace lf::planner {

int path_cost(const Path& path) {
  int last = static_cast<int>(path.size()) - 1;
  while (last > 0 && path[last - 1] == path.back()) --last;
  return std::max(last, 0);
}

int sum_of_costs(const std::vector<Path>& paths) {
  int total = 0;
  for (const auto& path : paths) total += path_cost(path);
  return total;
}

std::vector<Path> padded_to_common_length(std::vector<Path> paths) {
  std::size_t length = 0;
  for (const auto& path : paths) length = std::max(length, path.size());
  for (auto& path : paths) path.resize(length, path.back());
  return paths;
}

int makespan(const std::vector<Path>& paths) {
  int longest = 0;
  for (const auto& path : paths) longest = std::max(longest, static_cast<int>(path.size()) - 1);
  return longest;
}

int cost_lower_bound(const Instance& instance, std::size_t agent) {
  const AgentTask& task = instance.agents[agent];
  const double gap = (task.goal - task.start).norm() - instance.target_radius;
  return gap > 0 ? static_cast<int>(std::ceil(gap / instance.step_of(agent) - 1e-9)) : 0;
}

int sum_of_costs_lower_bound(const Instance& instance) {
  int total = 0;
  for (std::size_t i = 0; i < instance.agents.size(); ++i) total += cost_lower_bound(instance, i);
  return total;
}

}  // namespace lf::planner
