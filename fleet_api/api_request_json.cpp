#include "fleet_api/api_request_json.hpp"

#include "fleet_api/api_json_values.hpp"

namespace lf::api {
namespace {

using nlohmann::ordered_json;

template <class Values>
ordered_json list(const Values& values) {
  ordered_json array = ordered_json::array();
  for (const auto& value : values) array.push_back(value);
  return array;
}

ordered_json stream_list(const std::vector<Stream>& streams) {
  ordered_json array = ordered_json::array();
  for (const Stream stream : streams) array.push_back(to_string(stream));
  return array;
}

void add_robots(ordered_json& fields, const std::vector<std::string>& robots) {
  if (!robots.empty()) fields["robots"] = list(robots);
}

template <class Value>
void add_optional(ordered_json& fields, const char* key, const std::optional<Value>& value) {
  if (value) fields[key] = *value;
}

ordered_json goal_json(const GoalEntry& goal) {
  return {{"robot", goal.robot}, {"position", to_json(goal.position)}};
}

ordered_json obstacle_json(const ObstacleReport& obstacle) {
  ordered_json entry{{"id", obstacle.id}, {"shape", to_json(obstacle.shape)}};
  if (obstacle.velocity) entry["velocity"] = to_json(*obstacle.velocity);
  add_optional(entry, "ttl_ms", obstacle.ttl_ms);
  return entry;
}

ordered_json subscription_json(const StreamSubscription& subscription) {
  ordered_json entry{{"stream", to_string(subscription.stream)}};
  add_robots(entry, subscription.robots);
  add_optional(entry, "rate_hz", subscription.rate_hz);
  return entry;
}

// The fields of each request type, added to the envelope.
struct FieldWriter {
  ordered_json& fields;

  void operator()(const HelloRequest& hello) const {
    fields["protocol"] = hello.protocol;
    add_optional(fields, "client", hello.client);
  }
  void operator()(const SetGoalsRequest& set_goals) const {
    ordered_json& goals = fields["goals"] = ordered_json::array();
    for (const GoalEntry& goal : set_goals.goals) goals.push_back(goal_json(goal));
  }
  void operator()(const CancelGoalsRequest& cancel) const {
    if (!cancel.robots.empty()) fields["robots"] = list(cancel.robots);
    if (!cancel.goal_ids.empty()) fields["goal_ids"] = list(cancel.goal_ids);
  }
  void operator()(const ReportObstaclesRequest& report) const {
    ordered_json& obstacles = fields["obstacles"] = ordered_json::array();
    for (const ObstacleReport& obstacle : report.obstacles) {
      obstacles.push_back(obstacle_json(obstacle));
    }
  }
  void operator()(const RemoveObstaclesRequest& remove) const { fields["ids"] = list(remove.ids); }
  void operator()(const GetStateRequest& state) const { add_robots(fields, state.robots); }
  void operator()(const GetPlanRequest& plan) const { add_robots(fields, plan.robots); }
  void operator()(const GetMapSliceRequest& slice) const { fields["z"] = slice.z; }
  void operator()(const SubscribeRequest& subscribe) const {
    ordered_json& streams = fields["streams"] = ordered_json::array();
    for (const StreamSubscription& entry : subscribe.streams) {
      streams.push_back(subscription_json(entry));
    }
  }
  void operator()(const UnsubscribeRequest& unsubscribe) const {
    fields["streams"] = stream_list(unsubscribe.streams);
  }
  void operator()(const GetHistoryRequest& history) const {
    fields["kind"] = to_string(history.kind);
    add_robots(fields, history.robots);
    add_optional(fields, "from_ms", history.from_ms);
    add_optional(fields, "to_ms", history.to_ms);
    fields["limit"] = history.limit;
    add_optional(fields, "cursor", history.cursor);
  }
  void operator()(const SetPlannerRequest& planner) const {
    add_optional(fields, "rate_hz", planner.rate_hz);
    if (planner.trigger) fields["trigger"] = to_string(*planner.trigger);
    if (planner.goal_mode) fields["goal_mode"] = to_string(*planner.goal_mode);
    add_optional(fields, "time_limit_ms", planner.time_limit_ms);
    add_optional(fields, "commit_ahead_s", planner.commit_ahead_s);
    add_optional(fields, "robot_margin", planner.robot_margin);
  }
  void operator()(const PauseRequest&) const {}
  void operator()(const ResumeRequest&) const {}
  void operator()(const EmergencyStopRequest& stop) const { fields["mode"] = to_string(stop.mode); }
};

}  // namespace

ordered_json to_json(const ParsedRequest& request) {
  ordered_json line{{"type", request_type(request.request)}, {"id", to_json(request.id)}};
  add_optional(line, "token", request.token);
  std::visit(FieldWriter{line}, request.request);
  return line;
}

std::string to_line(const ParsedRequest& request) {
  return dump_line(to_json(request));
}

}  // namespace lf::api
