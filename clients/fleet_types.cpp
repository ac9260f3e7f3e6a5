#include "clients/fleet_types.hpp"

namespace lf::clients {
namespace {

using nlohmann::json;

Eigen::Vector3d point(const json& value) {
  return {value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>()};
}

// Fields that may be absent or null read as `fallback`.
template <class Value>
Value optional_field(const json& object, const char* key, Value fallback) {
  const auto found = object.find(key);
  if (found == object.end() || found->is_null()) return fallback;
  return found->get<Value>();
}

std::string text(const json& object, const char* key) {
  return optional_field<std::string>(object, key, "");
}

std::optional<RobotGoal> robot_goal(const json& robot) {
  const auto found = robot.find("goal");
  if (found == robot.end() || found->is_null()) return std::nullopt;
  return RobotGoal{found->at("goal_id").get<std::int64_t>(), point(found->at("position")),
                   found->at("state").get<std::string>()};
}

RobotSnapshot robot_snapshot(const json& robot) {
  RobotSnapshot snapshot;
  snapshot.id = robot.at("robot").get<std::string>();
  snapshot.kind = text(robot, "kind");
  snapshot.status = text(robot, "status");
  snapshot.lost = optional_field(robot, "lost", false);
  snapshot.seen = !robot.at("position").is_null();
  if (const auto seen = robot.find("last_seen_ms"); seen != robot.end() && !seen->is_null()) {
    snapshot.last_seen_ms = seen->get<std::int64_t>();
  }
  if (snapshot.seen) {
    snapshot.position = point(robot.at("position"));
    snapshot.velocity = point(robot.at("velocity"));
  }
  snapshot.yaw = optional_field(robot, "yaw", 0.0);
  snapshot.tracking_error = optional_field(robot, "tracking_error", 0.0);
  snapshot.plan_id = optional_field<std::int64_t>(robot, "plan_id", 0);
  snapshot.goal = robot_goal(robot);
  return snapshot;
}

PlannerSnapshot planner_snapshot(const json& planner) {
  PlannerSnapshot snapshot;
  snapshot.state = text(planner, "state");
  snapshot.rate_hz = optional_field(planner, "rate_hz", 0.0);
  snapshot.trigger = text(planner, "trigger");
  snapshot.goal_mode = text(planner, "goal_mode");
  snapshot.time_limit_ms = optional_field<std::int64_t>(planner, "time_limit_ms", 0);
  snapshot.commit_ahead_s = optional_field(planner, "commit_ahead_s", 0.0);
  snapshot.robot_margin = optional_field(planner, "robot_margin", 0.0);
  snapshot.statistics = planner.value("statistics", json::object());
  return snapshot;
}

}  // namespace

const RobotSnapshot* FleetSnapshot::robot(const std::string& id) const {
  for (const RobotSnapshot& snapshot : robots) {
    if (snapshot.id == id) return &snapshot;
  }
  return nullptr;
}

SessionInfo parse_session_info(const json& result) {
  SessionInfo info;
  info.server = text(result, "server");
  info.version = text(result, "version");
  info.protocol = optional_field(result, "protocol", 0);
  info.role = text(result, "role");
  info.time_ms = optional_field<std::int64_t>(result, "time_ms", 0);
  const json fleet = result.value("fleet", json::object());
  info.fleet.robots = optional_field(fleet, "robots", 0);
  info.fleet.lost = optional_field(fleet, "lost", 0);
  info.fleet.active_goals = optional_field(fleet, "active_goals", 0);
  info.fleet.queued_goals = optional_field(fleet, "queued_goals", 0);
  info.fleet.obstacles = optional_field(fleet, "obstacles", 0);
  info.fleet.planner = text(fleet, "planner");
  return info;
}

std::vector<GoalAck> parse_goal_acks(const json& result) {
  std::vector<GoalAck> acks;
  for (const json& goal : result.at("goals")) {
    acks.push_back({goal.at("robot").get<std::string>(), goal.at("goal_id").get<std::int64_t>(),
                    goal.at("state").get<std::string>()});
  }
  return acks;
}

std::vector<CancelledGoal> parse_cancelled_goals(const json& result) {
  std::vector<CancelledGoal> cancelled;
  for (const json& goal : result.at("cancelled")) {
    cancelled.push_back(
        {goal.at("robot").get<std::string>(), goal.at("goal_id").get<std::int64_t>()});
  }
  return cancelled;
}

std::vector<ObstacleAck> parse_obstacle_acks(const json& result) {
  std::vector<ObstacleAck> acks;
  for (const json& obstacle : result.at("obstacles")) {
    ObstacleAck ack{obstacle.at("id").get<std::string>(), obstacle.at("created").get<bool>(), {}};
    if (const auto expires = obstacle.find("expires_ms");
        expires != obstacle.end() && !expires->is_null()) {
      ack.expires_ms = expires->get<std::int64_t>();
    }
    acks.push_back(std::move(ack));
  }
  return acks;
}

RemovedObstacles parse_removed_obstacles(const json& result) {
  return {result.at("removed").get<std::vector<std::string>>(),
          result.at("unknown").get<std::vector<std::string>>()};
}

FleetSnapshot parse_fleet_snapshot(const json& result) {
  FleetSnapshot snapshot;
  snapshot.time_ms = optional_field<std::int64_t>(result, "time_ms", 0);
  for (const json& robot : result.at("robots")) snapshot.robots.push_back(robot_snapshot(robot));
  snapshot.obstacles = result.value("obstacles", json::array());
  snapshot.planner = planner_snapshot(result.value("planner", json::object()));
  return snapshot;
}

GoalEvent parse_goal_event(const json& data) {
  GoalEvent event;
  event.time_ms = data.at("time_ms").get<std::int64_t>();
  event.goal_id = data.at("goal_id").get<std::int64_t>();
  event.robot = data.at("robot").get<std::string>();
  event.position = point(data.at("position"));
  event.to = data.at("to").get<std::string>();
  if (const auto from = data.find("from"); from != data.end() && !from->is_null()) {
    event.from = from->get<std::string>();  // null when the goal was created
  }
  event.reason = text(data, "reason");
  return event;
}

RobotState parse_robot_state(const json& data) {
  RobotState state;
  state.robot = data.at("robot").get<std::string>();
  state.time_ms = optional_field<std::int64_t>(data, "time_ms", 0);
  state.kind = text(data, "kind");
  state.status = text(data, "status");
  state.lost = optional_field(data, "lost", false);
  state.position = point(data.at("position"));
  state.velocity = point(data.at("velocity"));
  state.yaw = optional_field(data, "yaw", 0.0);
  state.tracking_error = optional_field(data, "tracking_error", 0.0);
  state.plan_id = optional_field<std::int64_t>(data, "plan_id", 0);
  return state;
}

ObstacleChange parse_obstacle_change(const json& data) {
  return {optional_field<std::int64_t>(data, "time_ms", 0), data.at("change").get<std::string>(),
          data.at("id").get<std::string>(), data.value("obstacle", json())};
}

ServerEvent parse_server_event(const json& data) {
  return {optional_field<std::int64_t>(data, "time_ms", 0),
          data.at("kind").get<std::string>(),
          text(data, "robot"),
          text(data, "subject"),
          text(data, "message"),
          data.value("detail", json())};
}

}  // namespace lf::clients
