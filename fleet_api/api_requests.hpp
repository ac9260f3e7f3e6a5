// The requests of the TCP API, one struct per "type", and the request variant they form.
// Implements the request messages of docs/api.md; parse_request (api_parse.hpp) produces them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fleet_api/api_request_id.hpp"
#include "fleet_api/api_shapes.hpp"
#include "fleet_api/api_streams.hpp"

namespace lf::api {

// Opens a session: names the protocol version (and the client, for logs and history).
struct HelloRequest {
  static constexpr std::string_view kType = "hello";
  std::int64_t protocol = 0;
  std::optional<std::string> client;

  bool operator==(const HelloRequest&) const = default;
};

struct GoalEntry {
  std::string robot;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();

  bool operator==(const GoalEntry&) const = default;
};

// Partial update: robots not named keep their goals. The server numbers the goals (goal ids are
// its positive integers, unique across restarts); the reply pairs each robot with its goal id.
struct SetGoalsRequest {
  static constexpr std::string_view kType = "set_goals";
  std::vector<GoalEntry> goals;  // robots unique

  bool operator==(const SetGoalsRequest&) const = default;
};

// Exactly one of the two lists is non-empty.
struct CancelGoalsRequest {
  static constexpr std::string_view kType = "cancel_goals";
  std::vector<std::string> robots;
  std::vector<std::int64_t> goal_ids;

  bool operator==(const CancelGoalsRequest&) const = default;
};

struct ObstacleReport {
  std::string id;
  ObstacleShape shape;
  std::optional<Eigen::Vector3d> velocity;  // m/s; moving obstacles are spheres or cylinders
  std::optional<std::int64_t> ttl_ms;       // removed this long after the report, else never

  bool operator==(const ObstacleReport&) const = default;
};

// Upsert by id: a known id is replaced whole, a new one is added.
struct ReportObstaclesRequest {
  static constexpr std::string_view kType = "report_obstacles";
  std::vector<ObstacleReport> obstacles;  // ids unique

  bool operator==(const ReportObstaclesRequest&) const = default;
};

struct RemoveObstaclesRequest {
  static constexpr std::string_view kType = "remove_obstacles";
  std::vector<std::string> ids;

  bool operator==(const RemoveObstaclesRequest&) const = default;
};

struct GetStateRequest {
  static constexpr std::string_view kType = "get_state";
  std::vector<std::string> robots;  // empty: every robot

  bool operator==(const GetStateRequest&) const = default;
};

struct GetPlanRequest {
  static constexpr std::string_view kType = "get_plan";
  std::vector<std::string> robots;  // empty: every robot

  bool operator==(const GetPlanRequest&) const = default;
};

// The fleet map's occupied cells that a horizontal plane cuts (the web view's map layer).
struct GetMapSliceRequest {
  static constexpr std::string_view kType = "get_map_slice";
  double z = 0;  // metres: the plane's height

  bool operator==(const GetMapSliceRequest&) const = default;
};

struct StreamSubscription {
  Stream stream = Stream::server_events;
  std::vector<std::string> robots;  // plans, robot_states, goal_events; empty: every robot
  std::optional<double> rate_hz;    // robot_states only; set (default 10) for it

  bool operator==(const StreamSubscription&) const = default;
};

// Adds streams, or replaces the options of streams already subscribed.
struct SubscribeRequest {
  static constexpr std::string_view kType = "subscribe";
  std::vector<StreamSubscription> streams;  // streams unique

  bool operator==(const SubscribeRequest&) const = default;
};

struct UnsubscribeRequest {
  static constexpr std::string_view kType = "unsubscribe";
  std::vector<Stream> streams;

  bool operator==(const UnsubscribeRequest&) const = default;
};

enum class HistoryKind { goals, plans, events, telemetry };

// One page of history, oldest first, in [from_ms, to_ms).
struct GetHistoryRequest {
  static constexpr std::string_view kType = "get_history";
  HistoryKind kind = HistoryKind::events;
  std::vector<std::string> robots;  // empty: every robot
  std::optional<std::int64_t> from_ms;
  std::optional<std::int64_t> to_ms;
  std::int64_t limit = 0;             // 1 to 1000, default 100
  std::optional<std::string> cursor;  // next_cursor of the previous page

  bool operator==(const GetHistoryRequest&) const = default;
};

// one_shot: a goal set is planned once and not replanned while the robots fly it (the LF paper's
// "one-shot" baseline, docs/server.md).
enum class PlannerTrigger { periodic, event, one_shot };
enum class GoalMode { synchronous, asynchronous };

// Changes the named settings only; at least one is given.
struct SetPlannerRequest {
  static constexpr std::string_view kType = "set_planner";
  std::optional<double> rate_hz;
  std::optional<PlannerTrigger> trigger;
  std::optional<GoalMode> goal_mode;
  std::optional<std::int64_t> time_limit_ms;  // 0: automatic (the period less a tenth)
  std::optional<double> commit_ahead_s;       // s a new plan keeps the current one ahead
  std::optional<double> robot_margin;         // m added to the fleet's radius for planning

  bool operator==(const SetPlannerRequest&) const = default;
};

struct PauseRequest {
  static constexpr std::string_view kType = "pause";
  bool operator==(const PauseRequest&) const = default;
};

struct ResumeRequest {
  static constexpr std::string_view kType = "resume";
  bool operator==(const ResumeRequest&) const = default;
};

enum class StopMode { hold, land };

struct EmergencyStopRequest {
  static constexpr std::string_view kType = "emergency_stop";
  StopMode mode = StopMode::hold;

  bool operator==(const EmergencyStopRequest&) const = default;
};

using Request =
    std::variant<HelloRequest, SetGoalsRequest, CancelGoalsRequest, ReportObstaclesRequest,
                 RemoveObstaclesRequest, GetStateRequest, GetPlanRequest, GetMapSliceRequest,
                 SubscribeRequest, UnsubscribeRequest, GetHistoryRequest, SetPlannerRequest,
                 PauseRequest, ResumeRequest, EmergencyStopRequest>;

// A request with its envelope: the id to echo and the token, if the line carried one. (The
// envelope's "type" is the alternative held by `request`.)
struct ParsedRequest {
  RequestId id;
  std::optional<std::string> token;
  Request request;

  bool operator==(const ParsedRequest&) const = default;
};

// The "type" of a request, e.g. "set_goals".
std::string_view request_type(const Request& request);
// Every request type, in the order of the Request variant.
std::span<const std::string_view> request_types();

std::string_view to_string(HistoryKind kind);
std::string_view to_string(PlannerTrigger trigger);
std::string_view to_string(GoalMode mode);
std::string_view to_string(StopMode mode);
std::optional<HistoryKind> parse_history_kind(std::string_view name);
std::optional<PlannerTrigger> parse_planner_trigger(std::string_view name);
std::optional<GoalMode> parse_goal_mode(std::string_view name);
std::optional<StopMode> parse_stop_mode(std::string_view name);
// "goals, plans, events or telemetry" and the like, for error messages.
std::string history_kind_names();
std::string planner_trigger_names();
std::string goal_mode_names();
std::string stop_mode_names();

}  // namespace lf::api
