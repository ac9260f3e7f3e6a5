#include "sim_fleet/tools/command_barrier.hpp"

namespace lf::sim {

void CommandBarrier::expect(const std::vector<fleet::Pose>& batch) {
  owed_.clear();
  for (const fleet::Pose& pose : batch) {
    newest_pose_[pose.robot] = pose.stamp;
    if (!absent_.contains(pose.robot)) owed_[pose.robot] = pose.stamp;
  }
}

bool CommandBarrier::offer(const fleet::Command& command) {
  if (const auto owed = owed_.find(command.robot);
      owed != owed_.end() && command.stamp >= owed->second) {
    owed_.erase(owed);
    return true;
  }
  const auto newest = newest_pose_.find(command.robot);
  if (absent_.contains(command.robot) && newest != newest_pose_.end() &&
      command.stamp >= newest->second) {
    absent_.erase(command.robot);
    return true;
  }
  return false;
}

std::vector<std::string> CommandBarrier::owing() const {
  std::vector<std::string> robots;
  for (const auto& [robot, stamp] : owed_) robots.push_back(robot);
  return robots;
}

std::size_t CommandBarrier::give_up() {
  const std::size_t count = owed_.size();
  for (const auto& [robot, stamp] : owed_) absent_.insert(robot);
  owed_.clear();
  return count;
}

}  // namespace lf::sim
