#include "clients/missiond/mission.hpp"

namespace lf::missions {

Mission::Mission(const std::vector<std::string>& robots, GoalBookSettings settings,
                 GoalSampler sampler)
    : book_(robots, settings), sampler_(std::move(sampler)), settings_(settings) {}

void Mission::start(Seconds now) {
  if (!book_.started()) book_.start(now);
}

std::vector<GoalOrder> Mission::orders(Seconds now) {
  if (!book_.started()) return {};
  std::vector<GoalOrder> chosen;
  for (const std::string& id : book_.mission_robots()) {
    const RobotRecord& robot = *book_.find(id);
    if (robot.resend && robot.seen && robot.goal) chosen.push_back({id, *robot.goal});
  }
  chosen = choose(now, std::move(chosen));
  for (const GoalOrder& order : chosen) book_.mark_requested(order, now);
  return chosen;
}

void Mission::accepted(const std::vector<GoalAccepted>& goals, Seconds now) {
  for (const GoalAccepted& goal : goals) book_.accepted(goal, now);
}

void Mission::refused(const std::vector<GoalOrder>& orders, Seconds now) {
  for (const GoalOrder& order : orders) book_.refused(order.robot, now);
}

std::optional<GoalOrder> Mission::sample_for(const std::string& robot,
                                             const std::vector<GoalOrder>& chosen, Seconds now,
                                             const std::function<bool(const std::string&)>& skip) {
  const RobotRecord& record = *book_.find(robot);
  const auto goal = sampler_.sample(robot, record.position, book_.occupants(robot, chosen, skip));
  if (goal) return GoalOrder{robot, *goal};
  ++book_.statistics().counts().unplaceable;
  book_.postpone(robot, now + settings_.retry_pause_s);
  return std::nullopt;
}

bool Mission::ready_for_goal(const RobotRecord& robot, Seconds now) const {
  return robot.free() && robot.seen && !robot.resend && robot.retry_at_s <= now;
}

}  // namespace lf::missions
