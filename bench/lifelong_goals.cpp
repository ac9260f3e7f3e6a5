#include "bench/lifelong_goals.hpp"

#include <algorithm>

#include "clients/missiond/mission_region.hpp"

namespace lf::bench {
namespace {

missions::SamplerOptions reachable_from(const planner::Vec3& reference) {
  missions::SamplerOptions options;
  options.reachable_from = reference;
  return options;
}

}  // namespace

LifelongGoals::LifelongGoals(std::vector<planner::Vec3> initial_goals, double tolerance,
                             const planner::Instance& arena, const planner::Vec3& reference,
                             std::uint64_t seed)
    : goals_(std::move(initial_goals)),
      tolerance_(tolerance),
      sampler_(arena, missions::default_region(arena), seed, reachable_from(reference)),
      last_arrival_(goals_.size(), 0),
      longest_closed_(goals_.size(), 0) {}

std::vector<int> LifelongGoals::update(const std::vector<planner::Vec3>& positions, int tick) {
  std::vector<int> arrived;
  for (std::size_t robot = 0; robot < goals_.size(); ++robot) {
    if ((positions[robot] - goals_[robot]).norm() > tolerance_) continue;
    const auto goal = sampler_.sample(positions[robot], goals_of_others(robot));
    if (!goal) {
      ++sampling_failures_;  // it keeps its goal and arrives again next tick
      continue;
    }
    goals_[robot] = *goal;
    ++reached_;
    longest_closed_[robot] = std::max(longest_closed_[robot], tick - last_arrival_[robot]);
    last_arrival_[robot] = tick;
    arrived.push_back(static_cast<int>(robot));
  }
  return arrived;
}

std::vector<planner::Vec3> LifelongGoals::goals_of_others(std::size_t robot) const {
  std::vector<planner::Vec3> others;
  for (std::size_t other = 0; other < goals_.size(); ++other)
    if (other != robot) others.push_back(goals_[other]);
  return others;
}

int LifelongGoals::longest_wait(std::size_t robot, int tick) const {
  return std::max(longest_closed_[robot], tick - last_arrival_[robot]);
}

int LifelongGoals::max_wait(int tick) const {
  int longest = 0;
  for (std::size_t robot = 0; robot < goals_.size(); ++robot)
    longest = std::max(longest, longest_wait(robot, tick));
  return longest;
}

int LifelongGoals::robots_waiting_longer_than(int bound, int tick) const {
  int count = 0;
  for (std::size_t robot = 0; robot < goals_.size(); ++robot)
    count += longest_wait(robot, tick) > bound;
  return count;
}

}  // namespace lf::bench
