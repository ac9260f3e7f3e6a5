// What a control agent is doing with its robot, as it reports in RobotState, with the names the
// TCP API, the mission history and the tools print it by.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "fleet_api/name_table.hpp"

namespace lf::fleet {

// The values are the IDL's (lf_fleet.idl), checked in wire_conversions.cpp.
enum class AgentStatus : std::uint8_t {
  idle = 0,      // no plan yet: holding where it is
  tracking = 1,  // following a plan
  holding = 2,   // plan finished or stale: holding its last point
  failsafe = 3,  // pose lost: level attitude and slow descent (multirotor) or stop (ground)
};

inline constexpr NameTable<AgentStatus, 4> kAgentStatusNames{{{AgentStatus::idle, "idle"},
                                                              {AgentStatus::tracking, "tracking"},
                                                              {AgentStatus::holding, "holding"},
                                                              {AgentStatus::failsafe, "failsafe"}}};

constexpr const char* to_string(AgentStatus status) {
  return name_in(kAgentStatusNames, status, "unknown");
}

// None for anything but the four names above; readers that must refuse it name their field.
constexpr std::optional<AgentStatus> parse_agent_status(std::string_view name) {
  return value_in(kAgentStatusNames, name);
}

}  // namespace lf::fleet
