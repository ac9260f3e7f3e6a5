#include "clients/missiond/async_mission.hpp"

namespace lf::missions {

std::vector<GoalOrder> AsyncMission::choose(Seconds now, std::vector<GoalOrder> chosen) {
  for (const std::string& id : book_.mission_robots()) {
    if (!ready_for_goal(*book_.find(id), now)) continue;
    if (auto order = sample_for(id, chosen, now)) chosen.push_back(std::move(*order));
  }
  return chosen;
}

}  // namespace lf::missions
