#include "server/request_handler.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <sstream>

#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_reply.hpp"
#include "fleet_api/api_roles.hpp"
#include "fleet_api/history_page.hpp"
#include "planner/io/instance_json.hpp"
#include "planner/moving_obstacles.hpp"
#include "server/fleet_server.hpp"
#include "server/planning_problem.hpp"
#include "server/record_conversions.hpp"
#include "server/request_authorization.hpp"
#include "world/octomap_slice.hpp"

namespace lf::server {

namespace {

using nlohmann::ordered_json;

TimeMs now_ms() {
  return storage::unix_ms_now();
}

struct Reply {
  std::variant<ordered_json, api::ApiError> value;
  static Reply ok(ordered_json result) { return {std::move(result)}; }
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

std::string planner_state(FleetServer& server) {
  if (server.emergency_stopped()) return "emergency_stop";
  return server.loop().paused() ? "paused" : "running";
}

ordered_json fleet_summary(FleetServer& server) {
  const auto robots = server.fleet().robots();
  const auto goals = server.fleet().goals();
  const auto active = std::count_if(goals.begin(), goals.end(),
                                    [](const Goal& g) { return g.state == GoalState::active; });
  return {
      {"robots", robots.size()},
      {"lost", std::count_if(robots.begin(), robots.end(), [](const auto& r) { return r.lost; })},
      {"active_goals", active},
      {"queued_goals", static_cast<long>(goals.size()) - active},
      {"obstacles", server.fleet().obstacles().size()},
      {"planner", planner_state(server)}};
}

// Metres to the millimetre: what a drawing needs, in a third of the bytes.
double millimetres(double metres) {
  return std::round(metres * 1000) / 1000;
}

// The static world of the fleet file, as the instance format writes it (docs/instance-format.md):
// what a client draws the fleet in (the web view). With a map, its resolution and extent, so that
// a client knows which heights get_map_slice can cut.
ordered_json world_json(FleetServer& server) {
  const planner::Instance& fleet = server.options().fleet;
  // Only the static world is written: the map is described below (a map built in memory has no
  // file for the writer to name), the agents are the robots of get_state.
  planner::Instance static_world = fleet;
  static_world.octomap.reset();
  static_world.agents.clear();
  const auto instance = ordered_json::parse(planner::instance_to_json(static_world));
  ordered_json world = ordered_json::object();
  for (const char* key : {"workspace", "agent_radius", "obstacles"})
    if (instance.contains(key)) world[key] = instance[key];
  if (fleet.octomap) {
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
    fleet.octomap->getMetricMin(x0, y0, z0);
    fleet.octomap->getMetricMax(x1, y1, z1);
    world["map"] = {{"resolution", fleet.octomap->getResolution()},
                    {"min", {millimetres(x0), millimetres(y0), millimetres(z0)}},
                    {"max", {millimetres(x1), millimetres(y1), millimetres(z1)}}};
  }
  return world;
}

const char* guess_name(PredictedGuess::Kind kind) {
  switch (kind) {
    case PredictedGuess::Kind::ahead:
      return "ahead";
    case PredictedGuess::Kind::held:
      return "held";
    case PredictedGuess::Kind::turning_back:
      return "turning_back";
  }
  return "ahead";
}

// Where the planner predicts a moving obstacle, as it is told it this replan: each guess sampled
// every quarter second to its horizon as [t, x, y, z, radius] (the centre's z is 0 for a
// cylinder), so that a client draws what robots keep clear of.
ordered_json prediction_json(FleetServer& server, const ReportedObstacle& obstacle) {
  constexpr double kSamplePeriod = 0.25;
  const MovingPrediction settings = server.loop().settings().moving;
  const planner::Instance& fleet = server.options().fleet;
  const double horizon = prediction_horizon(settings, fleet);
  ordered_json guesses = ordered_json::array();
  for (const PredictedGuess& guess :
       predicted_guesses(obstacle, settings, fleet.workspace, horizon)) {
    const planner::PredictedMotion motion = planner::predicted_motion(guess.obstacle);
    const double end = planner::prediction_end(horizon, guess.obstacle);
    ordered_json path = ordered_json::array();
    for (int k = 0;; ++k) {
      const double t = std::min(k * kSamplePeriod, end);
      const Vec3 centre = motion.centre_at(t);
      path.push_back({t, millimetres(centre.x()), millimetres(centre.y()), millimetres(centre.z()),
                      millimetres(guess.obstacle.predicted_radius(motion.radius, t))});
      if (t >= end) break;
    }
    guesses.push_back({{"guess", guess_name(guess.kind)}, {"path", std::move(path)}});
  }
  return guesses;
}

ordered_json planner_json(FleetServer& server) {
  const LoopSettings settings = server.loop().settings();
  const LoopStatistics stats = server.loop().statistics();
  return {{"state", planner_state(server)},
          {"health", stats.degraded() ? "degraded" : "ok"},
          {"rate_hz", settings.rate_hz},
          {"trigger", std::string(api::to_string(settings.trigger))},
          {"goal_mode",
           server.fleet().goal_mode() == GoalMode::synchronous ? "synchronous" : "asynchronous"},
          {"time_limit_ms", settings.time_limit.count()},
          {"commit_ahead_s", settings.commit_ahead_s},
          {"robot_margin", settings.robot_margin},
          {"statistics",
           {{"replans", stats.replans},
            {"solved", stats.solved},
            {"partial", stats.partial},
            {"failed", stats.failed},
            {"failed_in_a_row", stats.failed_in_a_row},
            {"kept", stats.kept},
            {"held", stats.held},
            {"deadline_misses", stats.deadline_misses},
            {"hedges_dropped", stats.hedges_dropped},
            {"last_solve_ms", stats.last_solve_ms},
            {"achieved_rate_hz", stats.achieved_rate_hz},
            {"last_status", stats.last_status},
            {"last_message", stats.last_message},
            {"refuges", stats.last_refuges}}}};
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
    const TimeMs now = now_ms();
    const auto goals = server_.fleet().goals();
    ordered_json robots = ordered_json::array();
    for (const RobotRecord& robot : server_.fleet().robots()) {
      if (!request.robots.empty() &&
          std::find(request.robots.begin(), request.robots.end(), robot.id) == request.robots.end())
        continue;
      ordered_json entry = {
          {"robot", robot.id},
          {"kind", robot.kind == fleet::RobotKind::ground ? "ground" : "multirotor"},
          {"status", robot.state ? fleet::to_string(robot.state->status) : "unseen"},
          {"lost", robot.lost}};
      entry["position"] = robot.state ? vector_json(robot.state->position) : ordered_json();
      entry["velocity"] = robot.state ? vector_json(robot.state->velocity) : ordered_json();
      entry["yaw"] = robot.state ? ordered_json(robot.state->yaw) : ordered_json();
      // The active goal, else the queued one (synchronous missions queue them).
      auto goal = std::find_if(goals.begin(), goals.end(), [&](const Goal& g) {
        return g.robot == robot.id && g.state == GoalState::active;
      });
      if (goal == goals.end())
        goal = std::find_if(goals.begin(), goals.end(),
                            [&](const Goal& g) { return g.robot == robot.id; });
      entry["goal"] = goal == goals.end() ? ordered_json() : goal_json(*goal);
      entry["tracking_error"] =
          robot.state ? ordered_json(robot.state->tracking_error) : ordered_json();
      entry["plan_id"] = robot.state ? ordered_json(robot.state->plan_id) : ordered_json();
      entry["plan_age_ms"] = robot.plan_dispatched_ms > 0
                                 ? ordered_json(now - robot.plan_dispatched_ms)
                                 : ordered_json();
      entry["last_seen_ms"] = robot.state ? ordered_json(robot.last_heard_ms) : ordered_json();
      robots.push_back(std::move(entry));
    }
    ordered_json obstacles = ordered_json::array();
    for (const auto& obstacle : server_.fleet().obstacles()) {
      ordered_json entry = obstacle_json(obstacle);
      if (obstacle.moving()) entry["prediction"] = prediction_json(server_, obstacle);
      obstacles.push_back(std::move(entry));
    }
    return Reply::ok({{"time_ms", now},
                      {"robots", std::move(robots)},
                      {"obstacles", std::move(obstacles)},
                      {"planner", planner_json(server_)}});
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
  if (auto* error = std::get_if<api::ApiError>(&reply.value)) {
    error->id = request.id;
    return api::error_reply(*error);
  }
  return api::ok_reply(request.id, std::get<ordered_json>(reply.value));
}

}  // namespace lf::server
