// Whether a robot state read off the network can be a robot's at all: inside the workspace (give
// or take a metre), at speeds and accelerations no robot of the fleet reaches, with a tracking
// error and an uncertainty of sane size. The fleet model takes no other (issue 31, hostile
// samples): NaN is refused at the wire already, but 1e300 is a finite number.
#pragma once

#include <optional>
#include <string>

#include "fleet_api/robot_messages.hpp"
#include "planner/instance.hpp"

namespace lf::server {

struct PlausibleState {
  double workspace_slack_m = 1.0;  // how far outside the workspace a position may lie
  double max_speed_mps = 20.0;     // beyond any robot of the fleet (multirotors: 0.5 to 2)
  double max_acceleration_mps2 = 200.0;
  double max_error_m = 1000.0;  // tracking error and position uncertainty
};

// What makes `state` implausible, naming the field ("RobotState.position.z: -1e+06 is 1e+06 m
// outside the workspace"), or nothing.
std::optional<std::string> implausible(const fleet::RobotState& state,
                                       const planner::Workspace& workspace,
                                       const PlausibleState& limits = {});

}  // namespace lf::server
