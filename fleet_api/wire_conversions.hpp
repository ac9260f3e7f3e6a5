// Conversions between the in-process messages (robot_messages.hpp) and their IDL C forms.
// to_wire/from_wire for each message, both validating: InvalidMessage names the bad field.
#pragma once

#include "fleet_api/lf_fleet.h"
#include "fleet_api/robot_messages.hpp"
#include "fleet_api/wire_heartbeat.hpp"
#include "fleet_api/wire_plan.hpp"
#include "fleet_api/wire_validation.hpp"

namespace lf::dds {

WirePlan to_wire(const fleet::PlanMessage& plan);
lf_dds_RobotState to_wire(const fleet::RobotState& state);
lf_dds_Pose to_wire(const fleet::Pose& pose);
lf_dds_Command to_wire(const fleet::Command& command);
WireHeartbeat to_wire(const fleet::ServerHeartbeat& heartbeat);

fleet::PlanMessage from_wire(const lf_dds_Plan& plan);
fleet::RobotState from_wire(const lf_dds_RobotState& state);
fleet::Pose from_wire(const lf_dds_Pose& pose);
fleet::Command from_wire(const lf_dds_Command& command);
fleet::ServerHeartbeat from_wire(const lf_dds_ServerHeartbeat& heartbeat);

// The C sample that dds_write takes for a to_wire result.
template <class WireSample>
const void* sample_pointer(const WireSample& sample) {
  return &sample;
}
inline const void* sample_pointer(const WirePlan& plan) {
  return &plan.sample();
}
inline const void* sample_pointer(const WireHeartbeat& heartbeat) {
  return &heartbeat.sample();
}

}  // namespace lf::dds
