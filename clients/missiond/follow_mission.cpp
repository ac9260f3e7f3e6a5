#include "clients/missiond/follow_mission.hpp"

#include <algorithm>

#include "clients/missiond/slot_assignment.hpp"

namespace lf::missions {

FollowMission::FollowMission(const std::vector<std::string>& robots, GoalBookSettings settings,
                             GoalSampler sampler, FollowSettings follow)
    : Mission(robots, settings, std::move(sampler)),
      follow_(follow),
      // The circle stays inside the region while the target stays `radius` inside it.
      path_(sampler_.region(), follow.radius, follow.speed) {}

std::vector<Vec3> FollowMission::slots_around(const Vec3& target) const {
  return circle_slots(target, follow_.radius, static_cast<int>(book_.mission_robots().size()));
}

void FollowMission::observe_obstacle(const std::string& id, const Vec3& centre,
                                     const Vec3& velocity) {
  if (follow_.target.empty() || id != follow_.target) return;
  // A cylinder's centre has no height: the slots stay at the region's (a planar fleet's plane).
  observed_ = Vec3(centre.x(), centre.y(), sampler_.region().centre().z());
  observed_velocity_ = Vec3(velocity.x(), velocity.y(), 0);
}

std::optional<Vec3> FollowMission::target_now(Seconds now) const {
  if (follow_.target.empty()) return path_.at(book_.statistics().elapsed(now));
  if (!observed_) return std::nullopt;
  return *observed_ + follow_.lead_s * *observed_velocity_;
}

bool FollowMission::due(const Vec3& target, Seconds now) const {
  if (!last_target_ || (target - *last_target_).norm() > follow_.resend_distance) return true;
  // A robot that appeared late, or whose goal failed, joins at once.
  const auto& robots = book_.mission_robots();
  return std::any_of(robots.begin(), robots.end(), [&](const std::string& id) {
    const RobotRecord& robot = *book_.find(id);
    return robot.assignment == Assignment::needs_goal && ready_for_goal(robot, now);
  });
}

std::vector<GoalOrder> FollowMission::choose(Seconds now, std::vector<GoalOrder> chosen) {
  const std::optional<Vec3> seen = target_now(now);
  if (!seen) return chosen;  // the followed obstacle has not been reported yet
  const Vec3 target = *seen;
  if (!due(target, now)) return chosen;
  last_target_ = target;
  const std::vector<Vec3> slots = slots_around(target);
  // Every robot competes for the slots, so that the formation keeps its order; robots that
  // cannot move now (unseen, a re-send pending) keep their slot unused.
  std::vector<std::string> ids;
  std::vector<Vec3> references;
  for (const std::string& id : book_.mission_robots()) {
    const RobotRecord& robot = *book_.find(id);
    if (!robot.seen || robot.resend) continue;
    ids.push_back(id);
    // Its current goal, not its position: a translated formation then keeps every assignment.
    references.push_back(robot.goal.value_or(robot.position.value_or(target)));
  }
  const std::vector<int> slot_of = assign_slots(references, slots);
  const auto& mission = book_.mission_robots();
  const auto in_mission = [&](const std::string& other) {
    return std::find(mission.begin(), mission.end(), other) != mission.end();
  };
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vec3& slot = slots[static_cast<std::size_t>(slot_of[i])];
    // The slots are spaced by construction; only the others and the obstacles can block one.
    if (sampler_.goal_valid(ids[i], slot, book_.occupants(ids[i], {}, in_mission))) {
      chosen.push_back({ids[i], slot});
    } else {
      ++book_.statistics().counts().unplaceable;
    }
  }
  return chosen;
}

}  // namespace lf::missions
