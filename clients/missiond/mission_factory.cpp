#include "clients/missiond/mission_factory.hpp"

#include <algorithm>

#include "clients/missiond/async_mission.hpp"
#include "clients/missiond/follow_mission.hpp"
#include "clients/missiond/sync_mission.hpp"

namespace lf::missions {

std::unique_ptr<Mission> make_mission(const MissiondOptions& options) {
  GoalBookSettings settings;
  // A robot this near its goal when a reconnect finds the goal gone has reached it.
  settings.reach_tolerance = options.fleet.target_radius + 0.05;
  GoalSampler sampler(options.fleet, options.region, options.seed);
  switch (options.mode) {
    case MissionMode::sync:
      return std::make_unique<SyncMission>(options.robots, settings, std::move(sampler));
    case MissionMode::follow: {
      FollowSettings follow;
      follow.radius = options.follow_radius;
      follow.speed = options.target_speed;
      follow.resend_distance = std::clamp(options.follow_radius / 4, 0.1, 0.5);
      follow.target = options.target;
      follow.lead_s = options.target_lead_s;
      return std::make_unique<FollowMission>(options.robots, settings, std::move(sampler), follow);
    }
    case MissionMode::async:
      break;
  }
  return std::make_unique<AsyncMission>(options.robots, settings, std::move(sampler));
}

}  // namespace lf::missions
