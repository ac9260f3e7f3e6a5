#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>

#include "base/json_format.hpp"
#include "scenario/scenario_file.hpp"

// The writer of scenario_file.hpp; its reader is scenario_reader.cpp.
namespace lf::scenario {
namespace {

using base::ordered_json;
using world::BoxObstacle;
using world::CylinderObstacle;
using world::Obstacle;
using world::SphereObstacle;
using world::Vec2;

ordered_json to_json(const Vec3& v) {
  return ordered_json::array({v.x(), v.y(), v.z()});
}
ordered_json to_json(const Vec2& v) {
  return ordered_json::array({v.x(), v.y()});
}

ordered_json obstacle_to_json(const Obstacle& obstacle) {
  struct Writer {
    ordered_json operator()(const SphereObstacle& sphere) const {
      return {{"type", "sphere"}, {"center", to_json(sphere.center)}, {"radius", sphere.radius}};
    }
    ordered_json operator()(const CylinderObstacle& cylinder) const {
      return {{"type", "cylinder"},
              {"center", to_json(cylinder.center)},
              {"radius", cylinder.radius},
              {"z", ordered_json::array({cylinder.z_min, cylinder.z_max})}};
    }
    ordered_json operator()(const BoxObstacle& box) const {
      return {{"type", "box"}, {"min", to_json(box.min)}, {"max", to_json(box.max)}};
    }
  };
  return std::visit(Writer{}, obstacle);
}

ordered_json moving_obstacle_to_json(const Scenario::MovingObstacle& moving) {
  ordered_json entry{{"id", moving.id}};
  const ordered_json shape =
      std::visit([](const auto& s) { return obstacle_to_json(Obstacle(s)); }, moving.shape);
  entry.update(shape);
  entry["velocity"] = to_json(moving.velocity);
  entry["radius_growth"] = moving.radius_growth;
  if (std::isfinite(moving.horizon)) entry["horizon"] = moving.horizon;
  if (std::isfinite(moving.stops_after)) entry["stops_after"] = moving.stops_after;
  if (moving.hedge) entry["hedge"] = true;
  if (!moving.deficits.empty()) {
    ordered_json deficits = ordered_json::array();
    for (const auto& d : moving.deficits)
      deficits.push_back({{"agent", d.agent}, {"metres", d.metres}});
    entry["deficits"] = std::move(deficits);
    entry["deficit_recovery"] = moving.deficit_recovery;
  }
  return entry;
}

ordered_json agent_to_json(const Scenario::Agent& agent) {
  ordered_json entry = {
      {"id", agent.id}, {"start", to_json(agent.start)}, {"goal", to_json(agent.goal)}};
  if (agent.hold) entry["hold"] = true;
  if (agent.velocity != Vec3::Zero()) entry["velocity"] = to_json(agent.velocity);
  if (agent.kind) entry["kind"] = world::to_string(*agent.kind);
  if (agent.radius) entry["radius"] = *agent.radius;
  if (agent.max_speed) entry["max_speed"] = *agent.max_speed;
  if (agent.height) entry["height"] = *agent.height;
  return entry;
}

// The object form when a kind has its own limit, so that it reads back equal: each kind's own
// entry, else the workspace's kind's max_acceleration.
std::optional<ordered_json> acceleration_to_json(const Scenario& scenario) {
  if (!scenario.multirotor_max_acceleration && !scenario.ground_max_acceleration) {
    if (!scenario.max_acceleration) return std::nullopt;
    return ordered_json(*scenario.max_acceleration);  // 0 too: the default is not 0
  }
  const bool planar = scenario.workspace.planar();
  ordered_json limits = ordered_json::object();
  const auto add = [&](const char* kind, std::optional<double> own, bool workspace_kind) {
    if (!own && workspace_kind) own = scenario.max_acceleration;
    if (own) limits[kind] = *own;
  };
  add("multirotor", scenario.multirotor_max_acceleration, !planar);
  add("ground", scenario.ground_max_acceleration, planar);
  return limits;
}

// step_duration matters to moving obstacles, acceleration limits and per-agent speeds.
bool step_duration_matters(const Scenario& scenario) {
  const auto limited = [](const std::optional<double>& limit) { return limit.value_or(0) > 0; };
  if (!scenario.moving_obstacles.empty() || limited(scenario.max_acceleration) ||
      limited(scenario.multirotor_max_acceleration) || limited(scenario.ground_max_acceleration))
    return true;
  return std::any_of(scenario.agents.begin(), scenario.agents.end(),
                     [](const Scenario::Agent& agent) { return agent.max_speed.has_value(); });
}

}  // namespace

std::string scenario_to_json(const Scenario& scenario, const ScenarioWriteOptions& options) {
  ordered_json document;
  document["workspace"] = {{"min", to_json(scenario.workspace.min)},
                           {"max", to_json(scenario.workspace.max)}};
  document["obstacles"] = ordered_json::array();
  for (const Obstacle& obstacle : scenario.obstacles) {
    document["obstacles"].push_back(obstacle_to_json(obstacle));
  }
  if (scenario.octomap) {
    if (options.octomap_file.empty()) {
      throw ScenarioError("octomap: the instance has a map but no octomap_file to refer to it");
    }
    document["octomap"] = options.octomap_file;
  }
  document["agent_radius"] = scenario.agent_radius;
  document["target_radius"] = scenario.target_radius;
  document["travel_distance"] = scenario.travel_distance;
  document["agents"] = ordered_json::array();
  for (const Scenario::Agent& agent : scenario.agents)
    document["agents"].push_back(agent_to_json(agent));
  if (!scenario.moving_obstacles.empty()) {
    document["moving_obstacles"] = ordered_json::array();
    for (const auto& moving : scenario.moving_obstacles) {
      document["moving_obstacles"].push_back(moving_obstacle_to_json(moving));
    }
    document["prediction_horizon"] = scenario.prediction_horizon;
  }
  if (step_duration_matters(scenario)) document["step_duration"] = scenario.step_duration;
  if (auto limits = acceleration_to_json(scenario)) document["max_acceleration"] = *limits;
  return base::format_json(document);
}

}  // namespace lf::scenario
