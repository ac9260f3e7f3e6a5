// Lifelong tasks for the closed-loop benchmark: every robot has a goal, and when its executed
// position arrives within the tolerance the arrival is counted and it gets a new one from
// lf-missiond's goal sampler, which is asked for goals reachable from the robots' free space.
#pragma once

#include <cstdint>
#include <vector>

#include "clients/missiond/goal_sampler.hpp"
#include "planner/instance.hpp"

namespace lf::bench {

class LifelongGoals {
 public:
  // `tolerance`: how close to its goal an executed position counts as arrived (metres); new goals
  // lie in the arena's workspace shrunk by r and connect to `reference` (a generated start):
  // random poles can wall off pockets that no robot could reach.
  LifelongGoals(std::vector<planner::Vec3> initial_goals, double tolerance,
                const planner::Instance& arena, const planner::Vec3& reference, std::uint64_t seed);

  // Counts the robots at their goals at `tick` and gives each a new goal; returns them.
  std::vector<int> update(const std::vector<planner::Vec3>& positions, int tick);

  const std::vector<planner::Vec3>& goals() const { return goals_; }
  int reached() const { return reached_; }
  // The longest time any robot went without reaching a goal by `tick`, in cycles: between two
  // arrivals, or from its last arrival (or the start) to `tick`.
  int max_wait(int tick) const;
  // Robots whose longest wait by `tick` exceeds `bound` cycles.
  int robots_waiting_longer_than(int bound, int tick) const;
  // Arrivals for which no new goal could be drawn; the robot keeps its goal, and the arrival
  // counts once a later tick draws one.
  int sampling_failures() const { return sampling_failures_; }
  // Robot i's longest wait by `tick`, in cycles.
  int longest_wait(std::size_t robot, int tick) const;
  int unreachable_candidates() const { return sampler_.unreachable_candidates(); }

 private:
  std::vector<planner::Vec3> goals_of_others(std::size_t robot) const;

  std::vector<planner::Vec3> goals_;
  double tolerance_;
  missions::GoalSampler sampler_;
  std::vector<int> last_arrival_;    // tick of each robot's latest arrival (0: the start)
  std::vector<int> longest_closed_;  // each robot's longest wait between arrivals
  int reached_ = 0;
  int sampling_failures_ = 0;
};

}  // namespace lf::bench
