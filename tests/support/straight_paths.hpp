// Solutions for the validator's tests: every agent straight from its start to its goal.
#pragma once

#include <vector>

#include "planner/instance.hpp"

namespace lf::test {

// Straight line from `from` to `to` in `steps` equal steps.
inline planner::Path straight_path(const planner::Vec3& from, const planner::Vec3& to, int steps) {
  planner::Path path;
  for (int k = 0; k <= steps; ++k) path.push_back(from + (to - from) * (double(k) / steps));
  return path;
}

inline std::vector<planner::Path> straight_solution(const planner::Instance& instance, int steps) {
  std::vector<planner::Path> paths;
  for (const planner::AgentTask& agent : instance.agents)
    paths.push_back(straight_path(agent.start, agent.goal, steps));
  return paths;
}

}  // namespace lf::test
