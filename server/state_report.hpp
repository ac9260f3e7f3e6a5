// What lf-server reports of the fleet and of itself (docs/api.md, hello and get_state): the
// planner's state, settings and statistics, the robots, the live obstacles with the planner's
// predictions of the moving ones, and the static world a client draws them in.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "storage/records.hpp"

namespace lf::server {

class FleetServer;

// "running", "paused" or "emergency_stop".
std::string planner_state(FleetServer& server);
// get_state's and set_planner's planner: state, health, settings and statistics.
nlohmann::ordered_json planner_json(FleetServer& server);
// hello's fleet: robots, lost robots, goals, obstacles and the planner's state, counted.
nlohmann::ordered_json fleet_summary(FleetServer& server);
// hello's world: the fleet file's static world, and its map's resolution and extent.
nlohmann::ordered_json world_json(FleetServer& server);
// get_state's result as of `now`: only `robots` (every robot when empty).
nlohmann::ordered_json state_json(FleetServer& server, const std::vector<std::string>& robots,
                                  storage::TimeMs now);

// Metres to the millimetre: what a drawing needs, in a third of the bytes.
inline double millimetres(double metres) {
  return std::round(metres * 1000) / 1000;
}

}  // namespace lf::server
