#include "clients/missiond/sync_mission.hpp"

#include <algorithm>

namespace lf::missions {

bool SyncMission::round_over() const {
  const auto& robots = book_.mission_robots();
  return std::all_of(robots.begin(), robots.end(), [&](const std::string& id) {
    const RobotRecord& robot = *book_.find(id);
    return robot.seen && (robot.assignment == Assignment::arrived ||
                          (rounds_ == 0 && robot.assignment == Assignment::needs_goal));
  });
}

std::vector<GoalOrder> SyncMission::new_round(Seconds now, std::vector<GoalOrder> chosen) {
  ++rounds_;
  const auto& robots = book_.mission_robots();
  // Robots of the round that have no new goal yet are about to move: their spots are free.
  const auto about_to_move = [&](const std::string& other) {
    return std::find(robots.begin(), robots.end(), other) != robots.end() &&
           std::none_of(chosen.begin(), chosen.end(),
                        [&](const GoalOrder& order) { return order.robot == other; });
  };
  for (const std::string& id : robots) {
    if (auto order = sample_for(id, chosen, now, about_to_move)) chosen.push_back(*order);
  }
  return chosen;
}

std::vector<GoalOrder> SyncMission::choose(Seconds now, std::vector<GoalOrder> chosen) {
  if (chosen.empty() && round_over()) return new_round(now, std::move(chosen));
  for (const std::string& id : book_.mission_robots()) {
    const RobotRecord& robot = *book_.find(id);
    // Robots that arrived wait for the round; the others (failed, never placed) go now.
    if (robot.assignment != Assignment::needs_goal || !ready_for_goal(robot, now)) continue;
    if (rounds_ == 0) continue;  // the first round starts when every robot has appeared
    if (auto order = sample_for(id, chosen, now)) chosen.push_back(*order);
  }
  return chosen;
}

}  // namespace lf::missions
