// Typed views of the requests, results and stream events FleetClient exchanges with lf-server.
// Implements the shapes of docs/api.md (requests, results of set_goals/get_state/..., streams).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fleet_api/api_requests.hpp"
#include "fleet_api/api_shapes.hpp"
#include "fleet_api/api_streams.hpp"

namespace lf::clients {

// --- session ---

// hello's "fleet": the fleet when the connection was opened.
struct FleetSummary {
  int robots = 0;
  int lost = 0;
  int active_goals = 0;
  int queued_goals = 0;
  int obstacles = 0;
  std::string planner;  // running, paused or emergency_stop
};

// hello's result: who answered, and the connection's role (viewer, allocator or operator).
struct SessionInfo {
  std::string server;
  std::string version;
  int protocol = 0;
  std::string role;
  std::int64_t time_ms = 0;
  FleetSummary fleet;
};

// --- goals ---

struct GoalRequest {
  std::string robot;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

// set_goals pairs each robot with the goal the server created, in request order.
struct GoalAck {
  std::string robot;
  std::int64_t goal_id = 0;
  std::string state;  // active or queued
};

struct CancelledGoal {
  std::string robot;
  std::int64_t goal_id = 0;
};

// --- obstacles ---

// id, shape (api::SphereShape, CylinderShape or BoxShape), optional velocity, optional ttl_ms.
using ObstacleReport = api::ObstacleReport;
using ObstacleShape = api::ObstacleShape;

struct ObstacleAck {
  std::string id;
  bool created = false;                    // false: an obstacle with this id was replaced
  std::optional<std::int64_t> expires_ms;  // nullopt: never
};

struct RemovedObstacles {
  std::vector<std::string> removed;
  std::vector<std::string> unknown;  // never reported, already removed or expired
};

// --- state ---

struct RobotGoal {
  std::int64_t goal_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::string state;  // active or queued
};

struct RobotSnapshot {
  std::string id;
  std::string kind;    // multirotor or ground
  std::string status;  // idle, tracking, holding, failsafe; unseen before its first state
  bool lost = false;
  // False until the robot's agent has reported a state; position, velocity, yaw,
  // tracking_error and plan_id are then zero.
  bool seen = false;
  std::optional<std::int64_t> last_seen_ms;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0;
  double tracking_error = 0;
  std::int64_t plan_id = 0;  // 0: none
  std::optional<RobotGoal> goal;
};

struct PlannerSnapshot {
  std::string state;  // running, paused or emergency_stop
  double rate_hz = 0;
  std::string trigger;    // periodic or event
  std::string goal_mode;  // asynchronous or synchronous
  std::int64_t time_limit_ms = 0;
  double commit_ahead_s = 0;  // s
  double robot_margin = 0;    // m
  nlohmann::json statistics;  // replans, solved, partial, failed, ... (docs/api.md get_state)
};

struct FleetSnapshot {
  std::int64_t time_ms = 0;
  std::vector<RobotSnapshot> robots;
  nlohmann::json obstacles;  // the array of get_state, as sent
  PlannerSnapshot planner;

  // The robot with this id, or nullptr.
  const RobotSnapshot* robot(const std::string& id) const;
};

// get_history's filters; the result is the reply's JSON (kind, items, next_cursor).
struct HistoryQuery {
  api::HistoryKind kind = api::HistoryKind::events;
  std::vector<std::string> robots;
  std::optional<std::int64_t> from_ms;
  std::optional<std::int64_t> to_ms;
  std::optional<int> limit;           // 1 to 1000; server default 100
  std::optional<std::string> cursor;  // next_cursor of the previous page
};

// --- stream events ---

// A goal transition (goal_events): from is nullopt when the goal was created (to is then queued
// or active; an asynchronous goal's activation may follow as queued -> active).
struct GoalEvent {
  std::int64_t time_ms = 0;
  std::int64_t goal_id = 0;
  std::string robot;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<std::string> from;
  std::string to;      // queued, active, reached, cancelled or failed
  std::string reason;  // why cancelled or failed (superseded, unreachable, ...), else empty
};

// A robot's newest state (robot_states).
struct RobotState {
  std::string robot;
  std::int64_t time_ms = 0;
  std::string kind;
  std::string status;
  bool lost = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0;
  double tracking_error = 0;
  std::int64_t plan_id = 0;
};

// obstacle_changes: change is upserted, removed or expired; obstacle is null for the last two.
struct ObstacleChange {
  std::int64_t time_ms = 0;
  std::string change;
  std::string id;
  nlohmann::json obstacle;
};

// server_events: kind is robot_lost, robot_found, emergency_stop, planner_paused, ...
struct ServerEvent {
  std::int64_t time_ms = 0;
  std::string kind;
  std::string robot;
  std::string subject;
  std::string message;
  nlohmann::json detail;
};

// A "dropped" line: `count` events of `stream` were discarded because the client read too slowly
// (read the full record with get_history).
struct DroppedNotice {
  api::Stream stream = api::Stream::goal_events;
  std::int64_t seq = 0;
  std::int64_t count = 0;
};

// --- parsing the server's JSON (throw nlohmann::json::exception on a malformed shape) ---

SessionInfo parse_session_info(const nlohmann::json& result);
std::vector<GoalAck> parse_goal_acks(const nlohmann::json& result);
std::vector<CancelledGoal> parse_cancelled_goals(const nlohmann::json& result);
std::vector<ObstacleAck> parse_obstacle_acks(const nlohmann::json& result);
RemovedObstacles parse_removed_obstacles(const nlohmann::json& result);
FleetSnapshot parse_fleet_snapshot(const nlohmann::json& result);
GoalEvent parse_goal_event(const nlohmann::json& data);
RobotState parse_robot_state(const nlohmann::json& data);
ObstacleChange parse_obstacle_change(const nlohmann::json& data);
ServerEvent parse_server_event(const nlohmann::json& data);

}  // namespace lf::clients
