#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/text_file.hpp"
#include "scenario/file_fields.hpp"
#include "scenario/scenario_file.hpp"
#include "world/octomap_file.hpp"

// The reader of scenario_file.hpp; its writer is scenario_writer.cpp.
namespace lf::scenario {
namespace {

using namespace detail;
using world::BoxObstacle;
using world::CylinderObstacle;
using world::Obstacle;
using world::RobotKind;
using world::SphereObstacle;
using world::Vec2;
using world::Workspace;

// Each axis of `max` must be at least that of `min` (equal is a flat box or a planar workspace).
void require_ordered(const Vec3& min, const Vec3& max, const std::string& where) {
  for (int axis = 0; axis < 3; ++axis) {
    if (max[axis] < min[axis]) {
      fail(element(member(where, "max"), axis),
           "must not be less than " + element(member(where, "min"), axis));
    }
  }
}

// An axis-aligned box given by "min" and "max" corners.
std::pair<Vec3, Vec3> parse_corners(const json& value, const std::string& where) {
  const Vec3 min = fixed_vector<3>(required(value, "min", where), member(where, "min"));
  const Vec3 max = fixed_vector<3>(required(value, "max", where), member(where, "max"));
  require_ordered(min, max, where);
  return {min, max};
}

Workspace parse_workspace(const json& value, const std::string& where) {
  require_object(value, where);
  const auto [min, max] = parse_corners(value, where);
  return Workspace{min, max};
}

SphereObstacle parse_sphere(const json& value, const std::string& where) {
  SphereObstacle sphere;
  sphere.center = fixed_vector<3>(required(value, "center", where), member(where, "center"));
  sphere.radius = positive_number(required(value, "radius", where), member(where, "radius"));
  return sphere;
}

CylinderObstacle parse_cylinder(const json& value, const std::string& where) {
  CylinderObstacle cylinder;
  cylinder.center = fixed_vector<2>(required(value, "center", where), member(where, "center"));
  cylinder.radius = positive_number(required(value, "radius", where), member(where, "radius"));
  const Vec2 z = fixed_vector<2>(required(value, "z", where), member(where, "z"));
  if (z[1] < z[0]) fail(element(member(where, "z"), 1), "must not be less than z[0]");
  cylinder.z_min = z[0];
  cylinder.z_max = z[1];
  return cylinder;
}

BoxObstacle parse_box(const json& value, const std::string& where) {
  const auto [min, max] = parse_corners(value, where);
  return BoxObstacle{min, max};
}

Obstacle parse_obstacle(const json& value, const std::string& where) {
  require_object(value, where);
  const std::string type_path = member(where, "type");
  const json& type_value = required(value, "type", where);
  if (!type_value.is_string()) {
    fail(type_path, "expected a string, got " + describe(type_value));
  }
  const std::string& type = type_value.get_ref<const std::string&>();
  if (type == "sphere") return parse_sphere(value, where);
  if (type == "cylinder") return parse_cylinder(value, where);
  if (type == "box") return parse_box(value, where);
  fail(type_path, "unknown obstacle type '" + base::fields::shown_name(type) +
                      "' (expected sphere, cylinder or box)");
}

std::vector<Obstacle> parse_obstacles(const json* value) {
  std::vector<Obstacle> obstacles;
  if (value == nullptr) return obstacles;
  const json& array = require_array(*value, "obstacles");
  for (std::size_t i = 0; i < array.size(); ++i) {
    obstacles.push_back(parse_obstacle(array[i], element("obstacles", i)));
  }
  return obstacles;
}

// [{"agent": id, "metres": m}, ...]: robots already inside the clearance (see MovingObstacle).
std::vector<Scenario::MovingObstacle::Deficit> parse_deficits(const json& value,
                                                              const std::string& where) {
  std::vector<Scenario::MovingObstacle::Deficit> deficits;
  const json& array = require_array(value, where);
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string at = element(where, i);
    deficits.push_back(
        {non_empty_string(required(array[i], "agent", at), member(at, "agent")),
         non_negative_number(required(array[i], "metres", at), member(at, "metres"))});
  }
  return deficits;
}

Scenario::MovingObstacle parse_moving_obstacle(const json& value, const std::string& where) {
  Scenario::MovingObstacle moving;
  moving.id = non_empty_string(required(value, "id", where), member(where, "id"));
  const std::string labelled = base::fields::labelled(where, moving.id);
  const Obstacle shape = parse_obstacle(value, labelled);
  if (const auto* sphere = std::get_if<SphereObstacle>(&shape)) {
    moving.shape = *sphere;
  } else if (const auto* cylinder = std::get_if<CylinderObstacle>(&shape)) {
    moving.shape = *cylinder;
  } else {
    fail(member(labelled, "type"), "a moving obstacle is a sphere or a cylinder");
  }
  if (const json* velocity = optional(value, "velocity")) {
    moving.velocity = fixed_vector<3>(*velocity, member(labelled, "velocity"));
  }
  if (const json* growth = optional(value, "radius_growth")) {
    moving.radius_growth = non_negative_number(*growth, member(labelled, "radius_growth"));
  }
  if (const json* deficits = optional(value, "deficits")) {
    moving.deficits = parse_deficits(*deficits, member(labelled, "deficits"));
  }
  if (const json* horizon = optional(value, "horizon")) {
    moving.horizon = non_negative_number(*horizon, member(labelled, "horizon"));
  }
  if (const json* stop = optional(value, "stops_after")) {
    moving.stops_after = non_negative_number(*stop, member(labelled, "stops_after"));
  }
  if (const json* recovery = optional(value, "deficit_recovery")) {
    moving.deficit_recovery = non_negative_number(*recovery, member(labelled, "deficit_recovery"));
  }
  moving.hedge = optional_flag(value, "hedge", labelled);
  return moving;
}

std::vector<Scenario::MovingObstacle> parse_moving_obstacles(const json* value) {
  std::vector<Scenario::MovingObstacle> obstacles;
  if (value == nullptr) return obstacles;
  const json& array = require_array(*value, "moving_obstacles");
  for (std::size_t i = 0; i < array.size(); ++i) {
    require_object(array[i], element("moving_obstacles", i));
    obstacles.push_back(parse_moving_obstacle(array[i], element("moving_obstacles", i)));
  }
  return obstacles;
}

// A number (m/s^2) for the workspace's kind of robot (a planar workspace holds ground robots),
// or one per kind: {"multirotor": 3, "ground": 1.5}; a kind left out takes its default
// (step_dynamics.hpp).
void parse_acceleration_limits(const json& value, Scenario& scenario) {
  if (!value.is_object()) {
    scenario.max_acceleration = non_negative_number(value, "max_acceleration");
    return;
  }
  for (const auto& [key, entry] : value.items()) {
    if (key != "multirotor" && key != "ground") {
      fail(member("max_acceleration", key), "unknown robot kind (expected multirotor or ground)");
    }
  }
  if (const json* limit = optional(value, "multirotor")) {
    scenario.multirotor_max_acceleration =
        non_negative_number(*limit, "max_acceleration.multirotor");
  }
  if (const json* limit = optional(value, "ground")) {
    scenario.ground_max_acceleration = non_negative_number(*limit, "max_acceleration.ground");
  }
  scenario.max_acceleration = scenario.workspace.planar() ? scenario.ground_max_acceleration
                                                          : scenario.multirotor_max_acceleration;
}

// A number as messages show it: short when that reads back as the same number, else in full, so
// that two numbers shown alike are alike.
std::string metres(double value) {
  char text[32];
  for (const int digits : {6, 15, 17}) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

// A body of `radius` fits the workspace: 2 radius across x and y, and z for one that flies.
void require_fits(double radius, const Workspace& workspace, bool flies, const std::string& where) {
  constexpr std::string_view kAxes = "xyz";
  for (int axis = 0; axis < (flies ? 3 : 2); ++axis) {
    const double extent = workspace.max[axis] - workspace.min[axis];
    if (2 * radius > extent) {
      fail(where, "2 * " + metres(radius) + " m is wider than the workspace in " + kAxes[axis] +
                      " (" + metres(extent) + " m)");
    }
  }
}

RobotKind parse_kind(const json& value, const std::string& where) {
  if (!value.is_string()) fail(where, "expected a string, got " + describe(value));
  const std::string& name = value.get_ref<const std::string&>();
  if (const auto kind = world::robot_kind_named(name)) return *kind;
  fail(where, "unknown robot kind '" + base::fields::shown_name(name) +
                  "' (expected multirotor or ground)");
}

// A mixed fleet's per-agent fields; absent, the file's defaults apply.
void parse_body(const json& value, const std::string& labelled, Scenario::Agent& agent) {
  if (const json* radius = optional(value, "radius"))
    agent.radius = positive_number(*radius, member(labelled, "radius"));
  if (const json* speed = optional(value, "max_speed"))
    agent.max_speed = positive_number(*speed, member(labelled, "max_speed"));
  if (const json* kind = optional(value, "kind"))
    agent.kind = parse_kind(*kind, member(labelled, "kind"));
  if (const json* height = optional(value, "height"))
    agent.height = finite_number(*height, member(labelled, "height"));
}

// A ground robot moves in the plane of its start: its goal and velocity keep to that plane, and
// its top is not below it.
void check_ground_robot(const Scenario::Agent& agent, bool planar, const std::string& labelled) {
  const double z = agent.start.z();
  if (!planar && agent.goal.z() != z) {
    fail(element(member(labelled, "goal"), 2),
         "a ground robot stays in the plane of its start (z " + metres(z) + "), got " +
             metres(agent.goal.z()));
  }
  if (!planar && agent.velocity.z() != 0) {
    fail(element(member(labelled, "velocity"), 2),
         "a ground robot stays in the plane of its start (z velocity 0), got " +
             metres(agent.velocity.z()));
  }
  if (agent.height && *agent.height < z) {
    fail(member(labelled, "height"),
         "must not be below the start's z " + metres(z) + ", got " + metres(*agent.height));
  }
}

// The body an agent's fields describe is one the workspace can hold.
void check_body(const Scenario::Agent& agent, const Workspace& workspace, double agent_radius,
                const std::string& labelled) {
  const bool planar = workspace.planar();
  const RobotKind kind = agent.kind.value_or(planar ? RobotKind::ground : RobotKind::multirotor);
  if (planar && kind == RobotKind::multirotor) {
    fail(member(labelled, "kind"), "a planar workspace holds ground robots only");
  }
  if (agent.height && kind != RobotKind::ground) {
    fail(member(labelled, "height"), "only a ground robot has a height (this one is a multirotor)");
  }
  const bool flies = kind == RobotKind::multirotor;
  if (agent.radius) {
    require_fits(*agent.radius, workspace, flies, member(labelled, "radius"));
  } else if (flies) {
    require_fits(agent_radius, workspace, true, "agent_radius");  // x and y checked already
  }
  if (kind == RobotKind::ground) check_ground_robot(agent, planar, labelled);
}

Scenario::Agent parse_agent(const json& value, const std::string& where, const Workspace& workspace,
                            double agent_radius) {
  require_object(value, where);
  Scenario::Agent agent;
  agent.id = non_empty_string(required(value, "id", where), member(where, "id"));
  // The id joins the path so messages stay clear in files with hundreds of agents.
  const std::string labelled = base::fields::labelled(where, agent.id);
  agent.start = fixed_vector<3>(required(value, "start", labelled), member(labelled, "start"));
  agent.goal = fixed_vector<3>(required(value, "goal", labelled), member(labelled, "goal"));
  agent.hold = optional_flag(value, "hold", labelled);
  if (const json* velocity = optional(value, "velocity")) {
    agent.velocity = fixed_vector<3>(*velocity, member(labelled, "velocity"));
  }
  parse_body(value, labelled, agent);
  check_body(agent, workspace, agent_radius, labelled);
  return agent;
}

std::vector<Scenario::Agent> parse_agents(const json& value, const Workspace& workspace,
                                          double agent_radius) {
  const json& array = require_array(value, "agents");
  std::vector<Scenario::Agent> agents;
  agents.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    agents.push_back(parse_agent(array[i], element("agents", i), workspace, agent_radius));
  }
  return agents;
}

std::shared_ptr<const octomap::OcTree> load_octomap(const json& value,
                                                    const std::filesystem::path& base_dir) {
  const std::string name = non_empty_string(value, "octomap");
  const std::filesystem::path file(name);
  try {
    return world::read_octomap_file(file.is_absolute() ? file : base_dir / file, name);
  } catch (const world::MapFileError& error) {
    fail("octomap", error.what());
  }
}

Scenario parse_document(const json& document, const std::filesystem::path& base_dir) {
  require_object(document, "instance");
  Scenario scenario;
  scenario.workspace = parse_workspace(required(document, "workspace", ""), "workspace");
  scenario.obstacles = parse_obstacles(optional(document, "obstacles"));
  scenario.agent_radius = positive_number(required(document, "agent_radius", ""), "agent_radius");
  require_fits(scenario.agent_radius, scenario.workspace, false, "agent_radius");
  scenario.target_radius =
      positive_number(required(document, "target_radius", ""), "target_radius");
  scenario.travel_distance =
      positive_number(required(document, "travel_distance", ""), "travel_distance");
  scenario.agents =
      parse_agents(required(document, "agents", ""), scenario.workspace, scenario.agent_radius);
  scenario.moving_obstacles = parse_moving_obstacles(optional(document, "moving_obstacles"));
  if (const json* step = optional(document, "step_duration")) {
    scenario.step_duration = positive_number(*step, "step_duration");
  }
  if (const json* horizon = optional(document, "prediction_horizon")) {
    scenario.prediction_horizon = non_negative_number(*horizon, "prediction_horizon");
  }
  // Absent: plans a robot can fly, by its kind's default (0 in the file: kinematic steps).
  if (const json* limit = optional(document, "max_acceleration")) {
    parse_acceleration_limits(*limit, scenario);
  }
  // Last: the map is the expensive part, so cheap mistakes are reported first.
  if (const json* octomap = optional(document, "octomap")) {
    scenario.octomap = load_octomap(*octomap, base_dir);
  }
  return scenario;
}

// Runs a reader, turning field errors into ScenarioError, prefixed for files.
template <class Read>
auto rethrow_as_scenario_error(const std::string& prefix, Read read) {
  try {
    return read();
  } catch (const FieldError& error) {
    throw ScenarioError(prefix + error.what());
  }
}

}  // namespace

Scenario parse_scenario(std::string_view json_text, const std::filesystem::path& base_dir) {
  return rethrow_as_scenario_error(
      "", [&] { return parse_document(parse_json_text(json_text), base_dir); });
}

Scenario read_scenario_file(const std::filesystem::path& file) {
  std::string text;
  try {
    text = base::read_text_file(file, file.string());
  } catch (const base::FileReadError& error) {
    throw ScenarioError(error.what());
  }
  return rethrow_as_scenario_error(file.string() + ": ", [&] {
    return parse_document(parse_json_text(text), file.parent_path());
  });
}

}  // namespace lf::scenario
