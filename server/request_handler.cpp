#include "server/request_handler.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "fleet_api/api_json_values.hpp"
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_reply.hpp"
#include "fleet_api/api_roles.hpp"
#include "fleet_api/history_page.hpp"
#include "server/fleet_server.hpp"
#include "server/record_conversions.hpp"
#include "server/request_authorization.hpp"
#include "server/state_report.hpp"
#include "world/octomap_slice.hpp"

namespace lf::server {

namespace {

using nlohmann::ordered_json;

TimeMs now_ms() {
  return storage::unix_ms_now();
}

struct Reply {
  // A result, an error, or a result already serialized (shared by many replies).
  std::variant<ordered_json, api::ApiError, std::shared_ptr<const std::string>> value;
  static Reply ok(ordered_json result) { return {std::move(result)}; }
  static Reply text(std::shared_ptr<const std::string> result) { return {std::move(result)}; }
  static Reply error(api::ErrorCode code, std::string message, std::string field = {}) {
    return {api::ApiError{code, std::move(message), std::nullopt, std::move(field)}};
  }
};

// The first robot of the list the fleet does not have, as an unknown_robot error.
std::optional<Reply> unknown_robot(FleetServer& server, const std::vector<std::string>& robots,
                                   const std::string& field, const std::string& suffix = {}) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (server.fleet().knows(robots[i])) continue;
    const std::string at = field + "[" + std::to_string(i) + "]" + suffix;
    return Reply::error(api::ErrorCode::unknown_robot,
                        at + ": no robot \"" + robots[i] + "\" in the fleet", at);
  }
  return std::nullopt;
}

class Handler {
 public:
  Handler(FleetServer& server, ClientConnection& connection, const api::ParsedRequest& request,
          const api::Authorization& authorization)
      : server_(server), connection_(connection), request_(request), auth_(authorization) {}

  Reply operator()(const api::HelloRequest& hello) {
    if (auto error = protocol_error(hello)) return {std::move(*error)};
    ordered_json result = open_session("lf-server", request_, auth_, connection_);
    result["fleet"] = fleet_summary(server_);
    result["world"] = world_json(server_);
    return Reply::ok(std::move(result));
  }

  Reply operator()(const api::SetGoalsRequest& request) {
    std::vector<std::string> robots;
    for (const auto& entry : request.goals) robots.push_back(entry.robot);
    if (auto error = unknown_robot(server_, robots, "goals", ".robot")) return *error;
    if (server_.emergency_stopped())
      return Reply::error(api::ErrorCode::conflict,
                          "set_goals: the fleet is in emergency stop; resume first");
    std::vector<FleetModel::GoalRequest> goals;
    for (const auto& entry : request.goals) goals.push_back({entry.robot, entry.position});
    if (auto problem = server_.goal_feasibility().check(
            goals, server_.fleet().goals_alongside(robots), server_.fleet().obstacles()))
      return Reply::error(api::ErrorCode::invalid_argument, problem->message, problem->field);
    const auto created = server_.fleet().set_goals(goals, now_ms());
    server_.pump_goal_transitions();
    server_.loop().notify();
    ordered_json entries = ordered_json::array();
    const auto current = server_.fleet().goals();  // synchronous mode may still queue them
    for (const Goal& goal : created) {
      const auto now = std::find_if(current.begin(), current.end(),
                                    [&](const Goal& g) { return g.id == goal.id; });
      entries.push_back({{"robot", goal.robot},
                         {"goal_id", goal.id},
                         {"state", to_string(now == current.end() ? goal.state : now->state)}});
    }
    return Reply::ok({{"goals", std::move(entries)}});
  }

  Reply operator()(const api::CancelGoalsRequest& request) {
    if (auto error = unknown_robot(server_, request.robots, "robots")) return *error;
    const std::string reason =
        "cancelled by " + (auth_.name.empty() ? std::string("operator") : auth_.name);
    const auto cancelled = request.robots.empty()
                               ? server_.fleet().cancel_goal_ids(request.goal_ids, now_ms(), reason)
                               : server_.fleet().cancel_goals_of(request.robots, now_ms(), reason);
    if (!request.goal_ids.empty() && cancelled.empty())
      return Reply::error(api::ErrorCode::not_found, "goal_ids: no pending goal with these ids",
                          "goal_ids");
    server_.pump_goal_transitions();
    server_.loop().notify();
    ordered_json entries = ordered_json::array();
    for (const Goal& goal : cancelled)
      entries.push_back({{"robot", goal.robot}, {"goal_id", goal.id}});
    return Reply::ok({{"cancelled", std::move(entries)}});
  }

  Reply operator()(const api::ReportObstaclesRequest& request) {
    const TimeMs now = now_ms();
    std::set<std::string> known;
    for (const auto& obstacle : server_.fleet().obstacles()) known.insert(obstacle.id);
    std::vector<ReportedObstacle> obstacles;
    ordered_json entries = ordered_json::array();
    for (const auto& report : request.obstacles) {
      obstacles.push_back(from_report(report, now));
      const auto& obstacle = obstacles.back();
      entries.push_back({{"id", obstacle.id},
                         {"created", !known.contains(obstacle.id)},
                         {"expires_ms", obstacle.expires_ms ? ordered_json(*obstacle.expires_ms)
                                                            : ordered_json()}});
    }
    server_.fleet().upsert_obstacles(obstacles, now);
    for (const auto& obstacle : obstacles)
      server_.obstacle_event("upserted", &obstacle, obstacle.id);
    server_.loop().notify();
    return Reply::ok({{"obstacles", std::move(entries)}});
  }

  Reply operator()(const api::RemoveObstaclesRequest& request) {
    const auto unknown = server_.fleet().remove_obstacles(request.ids);
    ordered_json removed = ordered_json::array();
    for (const auto& id : request.ids) {
      if (std::find(unknown.begin(), unknown.end(), id) != unknown.end()) continue;
      removed.push_back(id);
      server_.obstacle_event("removed", nullptr, id);
    }
    server_.loop().notify();
    return Reply::ok({{"removed", std::move(removed)}, {"unknown", unknown}});
  }

  Reply operator()(const api::GetStateRequest& request) {
    if (auto error = unknown_robot(server_, request.robots, "robots")) return *error;
    if (!request.robots.empty()) return Reply::ok(state_json(server_, request.robots, now_ms()));
    // Every client polling the whole fleet shares one snapshot (state_snapshots.hpp).
    return Reply::text(server_.state_snapshots().current(
        [&] { return api::dump_line(state_json(server_, {}, now_ms())); }));
  }

  Reply operator()(const api::GetMapSliceRequest& request) {
    const planner::Instance& fleet = server_.options().fleet;
    ordered_json cells = ordered_json::array();
    bool truncated = false;
    if (fleet.octomap) {
      const world::MapSlice slice =
          world::occupied_slice(*fleet.octomap, request.z, fleet.workspace.min.head<2>(),
                                fleet.workspace.max.head<2>(), api::kMaxMapSliceCells);
      for (const world::SliceCell& cell : slice.cells)
        cells.push_back(
            {millimetres(cell.center.x()), millimetres(cell.center.y()), millimetres(cell.size)});
      truncated = slice.truncated;
    }
    return Reply::ok(
        {{"z", request.z},
         {"resolution", fleet.octomap ? ordered_json(fleet.octomap->getResolution()) : nullptr},
         {"cells", std::move(cells)},
         {"truncated", truncated}});
  }

  Reply operator()(const api::GetPlanRequest& request) {
    if (auto error = unknown_robot(server_, request.robots, "robots")) return *error;
    return Reply::ok(plan_json(server_.loop().current_plan(), request.robots));
  }

  Reply operator()(const api::SubscribeRequest& request) {
    for (std::size_t i = 0; i < request.streams.size(); ++i) {
      if (auto error = unknown_robot(server_, request.streams[i].robots,
                                     "streams[" + std::to_string(i) + "].robots"))
        return *error;
    }
    ordered_json streams = ordered_json::array();
    for (const auto& subscription : request.streams) {
      connection_.subscribe(subscription);
      streams.push_back({{"stream", std::string(api::to_string(subscription.stream))}, {"seq", 0}});
    }
    return Reply::ok({{"streams", std::move(streams)}});
  }

  Reply operator()(const api::UnsubscribeRequest& request) {
    ordered_json streams = ordered_json::array();
    for (const api::Stream stream : request.streams) {
      connection_.unsubscribe(stream);
      streams.push_back(std::string(api::to_string(stream)));
    }
    return Reply::ok({{"streams", std::move(streams)}});
  }

  Reply operator()(const api::GetHistoryRequest& request);

  // The settings a set_planner leaves must give the planner its time within the period
  // (docs/api.md); the field named is the request's that breaks it.
  static std::optional<Reply> time_limit_beyond_period(const api::SetPlannerRequest& request,
                                                       const LoopSettings& settings) {
    const std::int64_t limit_ms = settings.time_limit.count();
    if (api::time_limit_fits_period(limit_ms, settings.rate_hz)) return std::nullopt;
    std::ostringstream message;
    if (request.time_limit_ms) {
      message << "time_limit_ms: " << limit_ms << " ms is longer than the period of "
              << 1000.0 / settings.rate_hz << " ms at " << settings.rate_hz
              << " Hz (at most the period, or 0: automatic)";
      return Reply::error(api::ErrorCode::invalid_argument, message.str(), "time_limit_ms");
    }
    message << "rate_hz: " << settings.rate_hz << " Hz leaves a period of "
            << 1000.0 / settings.rate_hz << " ms, shorter than the time limit of " << limit_ms
            << " ms (lower time_limit_ms too, or set it to 0: automatic)";
    return Reply::error(api::ErrorCode::invalid_argument, message.str(), "rate_hz");
  }

  Reply operator()(const api::SetPlannerRequest& request) {
    LoopSettings settings = server_.loop().settings();
    if (request.rate_hz) settings.rate_hz = *request.rate_hz;
    if (request.trigger) settings.trigger = *request.trigger;
    if (request.time_limit_ms)
      settings.time_limit = std::chrono::milliseconds(*request.time_limit_ms);
    if (auto error = time_limit_beyond_period(request, settings)) return *error;
    if (request.commit_ahead_s) settings.commit_ahead_s = *request.commit_ahead_s;
    if (request.robot_margin) settings.robot_margin = *request.robot_margin;
    if (request.goal_mode)
      server_.fleet().set_goal_mode(*request.goal_mode == api::GoalMode::synchronous
                                        ? GoalMode::synchronous
                                        : GoalMode::asynchronous);
    server_.loop().set_settings(settings);
    server_.server_event("planner_settings",
                         "planner settings changed by " +
                             (auth_.name.empty() ? std::string("operator") : auth_.name));
    ordered_json planner = planner_json(server_);
    planner.erase("state");
    planner.erase("statistics");
    return Reply::ok(std::move(planner));
  }

  Reply operator()(const api::PauseRequest&) {
    if (server_.loop().paused())
      return Reply::error(api::ErrorCode::conflict, "the planner is " + planner_state(server_));
    server_.loop().pause();
    server_.server_event("planner_paused", "planner paused");
    return Reply::ok({{"planner", planner_state(server_)}});
  }

  Reply operator()(const api::ResumeRequest&) {
    if (!server_.loop().paused())
      return Reply::error(api::ErrorCode::conflict, "the planner is running");
    server_.set_emergency_stopped(false);
    server_.loop().resume();
    server_.server_event("planner_resumed", "planner resumed");
    return Reply::ok({{"planner", planner_state(server_)}});
  }

  Reply operator()(const api::EmergencyStopRequest& request) {
    const bool land = request.mode == api::StopMode::land;
    server_.set_emergency_stopped(true);
    const std::size_t robots = server_.loop().emergency_stop(land);
    const std::string by = auth_.name.empty() ? std::string("operator") : auth_.name;
    server_.server_event(
        "emergency_stop",
        std::string("emergency stop (").append(land ? "land" : "hold").append(") by ").append(by),
        {}, {{"mode", land ? "land" : "hold"}, {"robots", robots}});
    return Reply::ok({{"planner", planner_state(server_)},
                      {"mode", land ? "land" : "hold"},
                      {"robots", robots}});
  }

 private:
  FleetServer& server_;
  ClientConnection& connection_;
  const api::ParsedRequest& request_;
  const api::Authorization& auth_;
};

Reply Handler::operator()(const api::GetHistoryRequest& request) {
  if (auto error = unknown_robot(server_, request.robots, "robots")) return *error;
  auto reply = api::history_page(server_.store().history(), request);
  if (auto* error = std::get_if<api::ApiError>(&reply)) return {std::move(*error)};
  return Reply::ok(std::move(std::get<ordered_json>(reply)));
}

}  // namespace

std::string handle_request(FleetServer& server, const api::ParsedRequest& request,
                           ClientConnection& connection) {
  const auto authorized =
      authorize(server.access(), server.token_attempts(), request, connection, "lf-server");
  if (const auto* error = std::get_if<api::ApiError>(&authorized)) return api::error_reply(*error);
  Handler handler(server, connection, request, std::get<api::Authorization>(authorized));
  Reply reply = std::visit(handler, request.request);
  // What changes the fleet is seen by the next get_state, whoever asks.
  if (api::required_role(request.request) != api::Role::viewer)
    server.state_snapshots().invalidate();
  if (auto* error = std::get_if<api::ApiError>(&reply.value)) {
    error->id = request.id;
    return api::error_reply(*error);
  }
  if (const auto* text = std::get_if<std::shared_ptr<const std::string>>(&reply.value))
    return api::ok_reply_text(request.id, **text);
  return api::ok_reply(request.id, std::get<ordered_json>(reply.value));
}

}  // namespace lf::server
