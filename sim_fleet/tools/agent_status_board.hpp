// What the control agents say about their robots on lf/robot_state, as lf-sim hears it: the
// newest status and plan id of each robot of the fleet, and when it entered failsafe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "sim_fleet/fleet_config.hpp"

namespace lf::sim {

struct AgentReport {
  std::string robot;
  std::size_t states = 0;  // how many were heard
  fleet::TimeNs stamp = 0;
  fleet::AgentStatus status = fleet::AgentStatus::idle;
  std::uint64_t plan_id = 0;
  double tracking_error = 0;  // the agent's own estimate, metres
  // Stamps of the states that entered failsafe from another status (not the failsafe of a robot
  // whose agent has had no pose yet, which is where every agent starts).
  std::vector<fleet::TimeNs> failsafe_onsets;
};

class AgentStatusBoard {
 public:
  explicit AgentStatusBoard(const FleetConfig& config);

  // Keeps the newest state (by stamp) of each robot of the fleet; others are ignored.
  void on_states(const std::vector<fleet::RobotState>& states);

  // Whether the robot's agent has reported following plan `plan_id` (or a newer one).
  bool follows(const std::string& robot, std::uint64_t plan_id) const;
  const std::vector<AgentReport>& reports() const { return reports_; }

  // [{"id", "states", "status", "plan_id", "tracking_error_m", "failsafe_onsets_s" (since the
  // start)}] in fleet order.
  nlohmann::json to_json() const;

 private:
  std::vector<AgentReport> reports_;
  fleet::TimeNs start_;
};

}  // namespace lf::sim
