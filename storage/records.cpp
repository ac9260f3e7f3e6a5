#include "storage/records.hpp"

#include <array>
#include <chrono>
#include <utility>

#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

template <typename Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, const char*>, N>;

constexpr NameTable<GoalState, 5> kGoalStates{{{GoalState::queued, "queued"},
                                               {GoalState::active, "active"},
                                               {GoalState::reached, "reached"},
                                               {GoalState::cancelled, "cancelled"},
                                               {GoalState::failed, "failed"}}};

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

constexpr NameTable<fleet::AgentStatus, 4> kAgentStatuses{
    {{fleet::AgentStatus::idle, "idle"},
     {fleet::AgentStatus::tracking, "tracking"},
     {fleet::AgentStatus::holding, "holding"},
     {fleet::AgentStatus::failsafe, "failsafe"}}};

template <typename Enum, std::size_t N>
const char* name_of(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [entry, name] : table)
    if (entry == value) return name;
  return "unknown";
}

template <typename Enum, std::size_t N>
Enum parse_name(const NameTable<Enum, N>& table, std::string_view text, const std::string& field) {
  for (const auto& [entry, name] : table)
    if (text == name) return entry;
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

const char* to_string(GoalState state) {
  return name_of(kGoalStates, state);
}
GoalState parse_goal_state(std::string_view text, const std::string& field) {
  return parse_name(kGoalStates, text, field);
}

const char* to_string(PlanStatus status) {
  return name_of(kPlanStatuses, status);
}
PlanStatus parse_plan_status(std::string_view text, const std::string& field) {
  return parse_name(kPlanStatuses, text, field);
}

const char* to_string(EventKind kind) {
  return name_of(kEventKinds, kind);
}
EventKind parse_event_kind(std::string_view text, const std::string& field) {
  return parse_name(kEventKinds, text, field);
}

const char* status_name(fleet::AgentStatus status) {
  return name_of(kAgentStatuses, status);
}
fleet::AgentStatus parse_agent_status(std::string_view text, const std::string& field) {
  return parse_name(kAgentStatuses, text, field);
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
