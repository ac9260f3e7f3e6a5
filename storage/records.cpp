#include "storage/records.hpp"

#include <chrono>
#include <optional>

#include "fleet_api/name_table.hpp"
#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

using fleet::NameTable;

constexpr NameTable<PlanStatus, 4> kPlanStatuses{{{PlanStatus::solved, "solved"},
                                                  {PlanStatus::timeout, "timeout"},
                                                  {PlanStatus::partial, "partial"},
                                                  {PlanStatus::invalid, "invalid"}}};

constexpr NameTable<EventKind, 8> kEventKinds{{{EventKind::robot_lost, "robot_lost"},
                                               {EventKind::robot_found, "robot_found"},
                                               {EventKind::collision, "collision"},
                                               {EventKind::obstacle_changed, "obstacle_changed"},
                                               {EventKind::obstacle_removed, "obstacle_removed"},
                                               {EventKind::failure, "failure"},
                                               {EventKind::server_started, "server_started"},
                                               {EventKind::evasion, "evasion"}}};

// The value named `text`, or InvalidRecord naming `field` and every name it could have been.
template <typename Enum, std::size_t N>
Enum parse_name(const NameTable<Enum, N>& table, std::string_view text, const std::string& field) {
  if (const std::optional<Enum> value = fleet::value_in(table, text)) return *value;
  std::string expected;
  for (const auto& [entry, name] : table)
    expected.append(expected.empty() ? "" : ", ").append(name);
  throw InvalidRecord(field, std::string("unknown value '")
                                 .append(text)
                                 .append("' (expected one of ")
                                 .append(expected)
                                 .append(")"));
}

}  // namespace

TimeMs unix_ms_now() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

GoalState parse_goal_state(std::string_view text, const std::string& field) {
  return parse_name(fleet::kGoalStateNames, text, field);
}

const char* to_string(PlanStatus status) {
  return fleet::name_in(kPlanStatuses, status, "unknown");
}
PlanStatus parse_plan_status(std::string_view text, const std::string& field) {
  return parse_name(kPlanStatuses, text, field);
}

const char* to_string(EventKind kind) {
  return fleet::name_in(kEventKinds, kind, "unknown");
}
EventKind parse_event_kind(std::string_view text, const std::string& field) {
  return parse_name(kEventKinds, text, field);
}

fleet::AgentStatus parse_agent_status(std::string_view text, const std::string& field) {
  return parse_name(fleet::kAgentStatusNames, text, field);
}

const char* shape_name(const ObstacleShape& shape) {
  if (std::holds_alternative<SphereShape>(shape)) return "sphere";
  if (std::holds_alternative<CylinderShape>(shape)) return "cylinder";
  return "box";
}

TelemetryRecord TelemetryRecord::from_state(const fleet::RobotState& state) {
  return {.robot = state.robot,
          .time_ms = unix_ms(state.stamp),
          .position = state.position,
          .velocity = state.velocity,
          .tracking_error = state.tracking_error,
          .status = state.status,
          .plan_id = state.plan_id};
}

}  // namespace lf::storage
