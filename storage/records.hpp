// The plain records lf_storage writes and reads back: goals and their transitions, plans, events,
// obstacles and telemetry. Times are unix milliseconds (int64) throughout, as in the API.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "fleet_api/goal_state.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::storage {

using TimeMs = std::int64_t;

// Fleet-clock nanoseconds to unix milliseconds (rounded down).
constexpr TimeMs unix_ms(fleet::TimeNs t) {
  return t >= 0 ? t / 1'000'000 : -((-t + 999'999) / 1'000'000);
}
TimeMs unix_ms_now();

// The goal lifecycle and its names are the contracts' (fleet_api/goal_state.hpp).
using fleet::GoalState;
// Throws InvalidRecord naming `field` for anything but fleet::kGoalStateNames.
GoalState parse_goal_state(std::string_view text, const std::string& field = "goal.state");

// A goal's current row. Saving one appends a transition whenever its state differs from the
// stored one (and on creation), at updated_ms.
struct GoalRecord {
  std::string goal_id{};
  std::string robot{};  // the robot it is assigned to; empty while unassigned
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  GoalState state = GoalState::queued;
  TimeMs created_ms = 0;
  TimeMs updated_ms = 0;
  std::string reason{};  // why it was cancelled or failed (e.g. "unreachable"), or empty
};

// A goal as the history reports it: the record and when it first became active (empty if it never
// did), so that a reader sees how long it waited and how long it took.
struct GoalHistoryItem {
  GoalRecord goal{};
  std::optional<TimeMs> started_ms{};
};

struct GoalTransition {
  std::int64_t seq = 0;  // database order of the transitions
  std::string goal_id{};
  std::string robot{};
  std::optional<GoalState> from{};  // empty when the goal was created
  GoalState to = GoalState::queued;
  TimeMs time_ms = 0;
  std::string reason{};
};

// As the planner spells them ("solved", "timeout", "partial", "invalid").
enum class PlanStatus { solved, timeout, partial, invalid };
const char* to_string(PlanStatus status);
PlanStatus parse_plan_status(std::string_view text, const std::string& field = "plan.status");

struct PlanRecord {
  std::uint64_t plan_id = 0;     // the server's id (stored as int64: at most 2^63 - 1)
  TimeMs time_ms = 0;            // when the plan was made
  double solve_time_ms = 0;      // planner wall time
  std::optional<double> cost{};  // sum of costs; empty without a solution
  int robots = 0;
  PlanStatus status = PlanStatus::timeout;
  bool reused = false;        // the previous plan seeded this one
  int reused_from_step = -1;  // its step, -1 when not reused
  std::string message{};      // why it is invalid, or empty
};

enum class EventKind {
  robot_lost,
  robot_found,
  collision,         // reported by the simulator
  obstacle_changed,  // reported (added, moved, resized)
  obstacle_removed,
  failure,  // planning, dispatch or storage failures
  server_started,
  // Historical: lf-server's reflex, removed in issue 26, sent a robot on a dash from a moving
  // obstacle (detail.plan_id: the dash's own plan id). Older histories hold such rows, so the
  // kind is still read back; no server writes it now.
  evasion,
};
const char* to_string(EventKind kind);
EventKind parse_event_kind(std::string_view text, const std::string& field = "event.kind");

struct EventRecord {
  std::int64_t event_id = 0;  // assigned by the database; ignored when saving
  TimeMs time_ms = 0;
  EventKind kind = EventKind::failure;
  std::string robot{};    // the robot concerned, or empty
  std::string subject{};  // the other party: a robot or obstacle id, or empty
  std::string message{};
  nlohmann::json detail{};  // anything structured (null when there is nothing)
};

struct SphereShape {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
};
// Vertical axis, from z_min to z_max.
struct CylinderShape {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0;
  double z_min = 0;
  double z_max = 0;
};
struct BoxShape {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};
using ObstacleShape = std::variant<SphereShape, CylinderShape, BoxShape>;
// "sphere", "cylinder" or "box".
const char* shape_name(const ObstacleShape& shape);

// An obstacle as last reported: its shape at updated_ms, moving at `velocity` from then on.
struct ObstacleRecord {
  std::string obstacle_id{};
  ObstacleShape shape{};
  std::optional<Eigen::Vector3d> velocity{};  // m/s; empty for a static obstacle
  std::optional<TimeMs> expires_ms{};  // gone after this (time to live); empty: until removed
  TimeMs updated_ms = 0;
};

struct ObstacleRemoval {
  std::string obstacle_id{};
  TimeMs time_ms = 0;
};

// Throws InvalidRecord naming `field` for anything but fleet::kAgentStatusNames (written with
// fleet::to_string).
fleet::AgentStatus parse_agent_status(std::string_view text,
                                      const std::string& field = "telemetry.status");

struct TelemetryRecord {
  std::string robot{};
  TimeMs time_ms = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double tracking_error = 0;
  fleet::AgentStatus status = fleet::AgentStatus::idle;
  std::uint64_t plan_id = 0;

  static TelemetryRecord from_state(const fleet::RobotState& state);
};

}  // namespace lf::storage
