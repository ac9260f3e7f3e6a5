#include "server/state_report.hpp"

#include <octomap/OcTree.h>

#include <algorithm>

#include "planner/io/instance_json.hpp"
#include "planner/moving_obstacles.hpp"
#include "server/fleet_server.hpp"
#include "server/planning_problem.hpp"
#include "server/record_conversions.hpp"

namespace lf::server {
namespace {

using nlohmann::ordered_json;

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

}  // namespace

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

ordered_json state_json(FleetServer& server, const std::vector<std::string>& robots,
                        storage::TimeMs now) {
  const auto goals = server.fleet().goals();
  ordered_json robots_json = ordered_json::array();
  for (const RobotRecord& robot : server.fleet().robots()) {
    if (!robots.empty() && std::find(robots.begin(), robots.end(), robot.id) == robots.end())
      continue;
    ordered_json entry = {
        {"robot", robot.id},
        {"kind", world::to_string(robot.kind)},
        {"radius", robot.radius},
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
    robots_json.push_back(std::move(entry));
  }
  ordered_json obstacles = ordered_json::array();
  for (const auto& obstacle : server.fleet().obstacles()) {
    ordered_json entry = obstacle_json(obstacle);
    if (obstacle.moving()) entry["prediction"] = prediction_json(server, obstacle);
    obstacles.push_back(std::move(entry));
  }
  return {{"time_ms", now},
          {"robots", std::move(robots_json)},
          {"obstacles", std::move(obstacles)},
          {"planner", planner_json(server)}};
}

}  // namespace lf::server
