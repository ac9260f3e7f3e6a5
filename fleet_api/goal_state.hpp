// The goal lifecycle, shared by the server's fleet model, the mission history and the clients:
// queued -> active -> reached, or cancelled / failed (with a reason such as "unreachable") from
// either. Its names are those of the TCP API (docs/api.md) and of the history's rows.
#pragma once

#include <optional>
#include <string_view>

#include "fleet_api/name_table.hpp"

namespace lf::fleet {

enum class GoalState { queued, active, reached, cancelled, failed };

inline constexpr NameTable<GoalState, 5> kGoalStateNames{{{GoalState::queued, "queued"},
                                                          {GoalState::active, "active"},
                                                          {GoalState::reached, "reached"},
                                                          {GoalState::cancelled, "cancelled"},
                                                          {GoalState::failed, "failed"}}};

constexpr const char* to_string(GoalState state) {
  return name_in(kGoalStateNames, state, "unknown");
}

// None for anything but the five names above; readers that must refuse it name their field.
constexpr std::optional<GoalState> parse_goal_state(std::string_view name) {
  return value_in(kGoalStateNames, name);
}

// queued and active are pending: the server restores them after a restart.
constexpr bool is_pending(GoalState state) {
  return state == GoalState::queued || state == GoalState::active;
}

}  // namespace lf::fleet
