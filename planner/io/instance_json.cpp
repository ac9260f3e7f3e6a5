#include "planner/io/instance_json.hpp"

#include <cmath>
#include <fstream>

#include "planner/io/json_fields.hpp"
#include "planner/io/json_format.hpp"
#include "planner/io/octomap_file.hpp"
#include "planner/metrics.hpp"
#include "planner/step_dynamics.hpp"

namespace lf::planner {
namespace {

using io_detail::describe;
using io_detail::element;
using io_detail::fail;
using io_detail::finite_number;
using io_detail::fixed_vector;
using io_detail::json;
using io_detail::member;
using io_detail::ordered_json;
using io_detail::positive_number;
using io_detail::required;

// ---- Reading instances ----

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
  io_detail::require_object(value, where);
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
  io_detail::require_object(value, where);
  const std::string type_path = member(where, "type");
  const json& type_value = required(value, "type", where);
  if (!type_value.is_string()) {
    fail(type_path, "expected a string, got " + io_detail::describe(type_value));
  }
  const std::string& type = type_value.get_ref<const std::string&>();
  if (type == "sphere") return parse_sphere(value, where);
  if (type == "cylinder") return parse_cylinder(value, where);
  if (type == "box") return parse_box(value, where);
  fail(type_path, "unknown obstacle type '" + type + "' (expected sphere, cylinder or box)");
}

std::vector<Obstacle> parse_obstacles(const json* value) {
  std::vector<Obstacle> obstacles;
  if (value == nullptr) return obstacles;
  const json& array = io_detail::require_array(*value, "obstacles");
  for (std::size_t i = 0; i < array.size(); ++i) {
    obstacles.push_back(parse_obstacle(array[i], element("obstacles", i)));
  }
  return obstacles;
}

double non_negative_number(const json& value, const std::string& where) {
  const double number = finite_number(value, where);
  if (number < 0) fail(where, "must not be negative, got " + io_detail::describe(value));
  return number;
}

// An optional true or false member of `value`; absent is false.
bool optional_flag(const json& value, const char* key, const std::string& where) {
  const json* flag = io_detail::optional(value, key);
  if (flag == nullptr) return false;
  if (!flag->is_boolean())
    fail(member(where, key), "expected true or false, got " + describe(*flag));
  return flag->get<bool>();
}

// [{"agent": id, "metres": m}, ...]: robots already inside the clearance (see MovingObstacle).
std::vector<MovingObstacle::Deficit> parse_deficits(const json& value, const std::string& where) {
  std::vector<MovingObstacle::Deficit> deficits;
  const json& array = io_detail::require_array(value, where);
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string at = element(where, i);
    deficits.push_back(
        {io_detail::non_empty_string(required(array[i], "agent", at), member(at, "agent")),
         non_negative_number(required(array[i], "metres", at), member(at, "metres"))});
  }
  return deficits;
}

MovingObstacle parse_moving_obstacle(const json& value, const std::string& where) {
  MovingObstacle moving;
  moving.id = io_detail::non_empty_string(required(value, "id", where), member(where, "id"));
  const std::string labelled = where + " (" + moving.id + ")";
  const Obstacle shape = parse_obstacle(value, labelled);
  if (const auto* sphere = std::get_if<SphereObstacle>(&shape)) {
    moving.shape = *sphere;
  } else if (const auto* cylinder = std::get_if<CylinderObstacle>(&shape)) {
    moving.shape = *cylinder;
  } else {
    fail(member(labelled, "type"), "a moving obstacle is a sphere or a cylinder");
  }
  if (const json* velocity = io_detail::optional(value, "velocity")) {
    moving.velocity = fixed_vector<3>(*velocity, member(labelled, "velocity"));
  }
  if (const json* growth = io_detail::optional(value, "radius_growth")) {
    moving.radius_growth = non_negative_number(*growth, member(labelled, "radius_growth"));
  }
  if (const json* deficits = io_detail::optional(value, "deficits")) {
    moving.deficits = parse_deficits(*deficits, member(labelled, "deficits"));
  }
  if (const json* horizon = io_detail::optional(value, "horizon")) {
    moving.horizon = non_negative_number(*horizon, member(labelled, "horizon"));
  }
  if (const json* stop = io_detail::optional(value, "stops_after")) {
    moving.stops_after = non_negative_number(*stop, member(labelled, "stops_after"));
  }
  if (const json* recovery = io_detail::optional(value, "deficit_recovery")) {
    moving.deficit_recovery = non_negative_number(*recovery, member(labelled, "deficit_recovery"));
  }
  moving.hedge = optional_flag(value, "hedge", labelled);
  return moving;
}

std::vector<MovingObstacle> parse_moving_obstacles(const json* value) {
  std::vector<MovingObstacle> obstacles;
  if (value == nullptr) return obstacles;
  const json& array = io_detail::require_array(*value, "moving_obstacles");
  for (std::size_t i = 0; i < array.size(); ++i) {
    io_detail::require_object(array[i], element("moving_obstacles", i));
    obstacles.push_back(parse_moving_obstacle(array[i], element("moving_obstacles", i)));
  }
  return obstacles;
}

// A number (m/s^2), or one per kind of robot: {"multirotor": 3, "ground": 1.5}, of which the
// workspace's kind applies (a planar workspace holds ground robots); a kind left out takes its
// default (step_dynamics.hpp).
double parse_acceleration_limit(const json& value, bool planar) {
  if (!value.is_object()) return non_negative_number(value, "max_acceleration");
  for (const auto& [key, entry] : value.items()) {
    if (key != "multirotor" && key != "ground") {
      fail("max_acceleration." + key, "unknown robot kind (expected multirotor or ground)");
    }
  }
  const char* kind = planar ? "ground" : "multirotor";
  if (const json* limit = io_detail::optional(value, kind)) {
    return non_negative_number(*limit, std::string("max_acceleration.") + kind);
  }
  return default_max_acceleration(planar);
}

AgentTask parse_agent(const json& value, const std::string& where) {
  io_detail::require_object(value, where);
  AgentTask agent;
  agent.id = io_detail::non_empty_string(required(value, "id", where), member(where, "id"));
  // The id joins the path so messages stay clear in files with hundreds of agents.
  const std::string labelled = where + " (" + agent.id + ")";
  agent.start = fixed_vector<3>(required(value, "start", labelled), member(labelled, "start"));
  agent.goal = fixed_vector<3>(required(value, "goal", labelled), member(labelled, "goal"));
  agent.hold = optional_flag(value, "hold", labelled);
  if (const json* velocity = io_detail::optional(value, "velocity")) {
    agent.velocity = fixed_vector<3>(*velocity, member(labelled, "velocity"));
  }
  return agent;
}

std::vector<AgentTask> parse_agents(const json& value) {
  const json& array = io_detail::require_array(value, "agents");
  std::vector<AgentTask> agents;
  agents.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    agents.push_back(parse_agent(array[i], element("agents", i)));
  }
  return agents;
}

std::shared_ptr<const octomap::OcTree> load_octomap(const json& value,
                                                    const std::filesystem::path& base_dir) {
  const std::string name = io_detail::non_empty_string(value, "octomap");
  const std::filesystem::path file(name);
  try {
    return read_octomap_file(file.is_absolute() ? file : base_dir / file, name);
  } catch (const FormatError& error) {
    fail("octomap", error.what());
  }
}

Instance parse_instance_document(const json& document, const std::filesystem::path& base_dir) {
  io_detail::require_object(document, "instance");
  Instance instance;
  instance.workspace = parse_workspace(required(document, "workspace", ""), "workspace");
  instance.obstacles = parse_obstacles(io_detail::optional(document, "obstacles"));
  instance.agent_radius = positive_number(required(document, "agent_radius", ""), "agent_radius");
  instance.target_radius =
      positive_number(required(document, "target_radius", ""), "target_radius");
  instance.travel_distance =
      positive_number(required(document, "travel_distance", ""), "travel_distance");
  instance.agents = parse_agents(required(document, "agents", ""));
  instance.moving_obstacles =
      parse_moving_obstacles(io_detail::optional(document, "moving_obstacles"));
  if (const json* step = io_detail::optional(document, "step_duration")) {
    instance.step_duration = positive_number(*step, "step_duration");
  }
  if (const json* horizon = io_detail::optional(document, "prediction_horizon")) {
    instance.prediction_horizon = non_negative_number(*horizon, "prediction_horizon");
  }
  // Plans a robot can fly by default: each kind's limit unless the file says otherwise (0 for
  // kinematic steps, which may turn or stop at once).
  instance.max_acceleration = default_max_acceleration(instance.workspace.planar());
  if (const json* limit = io_detail::optional(document, "max_acceleration")) {
    instance.max_acceleration = parse_acceleration_limit(*limit, instance.workspace.planar());
  }
  // Last: the map is the expensive part, so cheap mistakes are reported first.
  if (const json* octomap = io_detail::optional(document, "octomap")) {
    instance.octomap = load_octomap(*octomap, base_dir);
  }
  return instance;
}

// ---- Writing instances ----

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

ordered_json moving_obstacle_to_json(const MovingObstacle& moving) {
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

ordered_json agent_to_json(const AgentTask& agent) {
  ordered_json entry = {
      {"id", agent.id}, {"start", to_json(agent.start)}, {"goal", to_json(agent.goal)}};
  if (agent.hold) entry["hold"] = true;
  if (agent.velocity != Vec3::Zero()) entry["velocity"] = to_json(agent.velocity);
  return entry;
}

// ---- Solutions ----

ordered_json path_to_json(const Path& path) {
  ordered_json points = ordered_json::array();
  for (const Vec3& point : path) points.push_back(to_json(point));
  return points;
}

ordered_json paths_to_json(const Instance& instance, const PlanResult& result) {
  ordered_json paths = ordered_json::array();
  if (result.status != PlanStatus::solved) return paths;
  if (result.paths.size() != instance.agents.size()) {
    throw std::invalid_argument("solution_to_json: " + std::to_string(result.paths.size()) +
                                " paths for " + std::to_string(instance.agents.size()) + " agents");
  }
  for (std::size_t i = 0; i < result.paths.size(); ++i) {
    paths.push_back({{"id", instance.agents[i].id}, {"path", path_to_json(result.paths[i])}});
  }
  return paths;
}

std::optional<double> optional_number(const json& document, std::string_view key) {
  const json* value = io_detail::optional(document, key);
  if (value == nullptr) return std::nullopt;
  return finite_number(*value, std::string(key));
}

std::optional<int> optional_count(const json& document, std::string_view key) {
  const json* value = io_detail::optional(document, key);
  if (value == nullptr) return std::nullopt;
  return static_cast<int>(io_detail::non_negative_integer(*value, std::string(key)));
}

bool parse_status(const json& value) {
  if (value == "solved") return true;
  if (value == "unsolved") return false;
  fail("status", "expected \"solved\" or \"unsolved\", got " + io_detail::describe(value));
}

void parse_solution_paths(const json& value, Solution& solution) {
  const json& array = io_detail::require_array(value, "paths");
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string where = element("paths", i);
    io_detail::require_object(array[i], where);
    const std::string id =
        io_detail::non_empty_string(required(array[i], "id", where), member(where, "id"));
    const std::string labelled = where + " (" + id + ")";
    const json& points =
        io_detail::require_array(required(array[i], "path", labelled), member(labelled, "path"));
    Path path;
    path.reserve(points.size());
    for (std::size_t t = 0; t < points.size(); ++t) {
      path.push_back(fixed_vector<3>(points[t], element(member(labelled, "path"), t)));
    }
    solution.ids.push_back(id);
    solution.paths.push_back(std::move(path));
  }
}

Solution parse_solution_document(const json& document) {
  io_detail::require_object(document, "solution");
  Solution solution;
  solution.solved = parse_status(required(document, "status", ""));
  solution.agents = io_detail::non_negative_integer(required(document, "agents", ""), "agents");
  solution.time_to_first_ms = optional_number(document, "time_to_first_ms");
  solution.elapsed_ms = optional_number(document, "elapsed_ms");
  solution.soc = optional_count(document, "soc");
  solution.makespan = optional_count(document, "makespan");
  parse_solution_paths(required(document, "paths", ""), solution);
  if (solution.solved && solution.paths.size() != solution.agents) {
    fail("paths", "expected " + std::to_string(solution.agents) + " entries (one per agent), got " +
                      std::to_string(solution.paths.size()));
  }
  return solution;
}

// Runs a reader, turning field errors into the public error type, prefixed for files.
template <class Error, class Read>
auto rethrow_as(const std::string& prefix, Read read) {
  try {
    return read();
  } catch (const io_detail::FieldError& error) {
    throw Error(prefix + error.what());
  }
}

std::string read_text(const std::filesystem::path& file) {
  return io_detail::read_file_or_fail(file, file.string());
}

}  // namespace

Instance parse_instance(std::string_view json_text, const std::filesystem::path& base_dir) {
  return rethrow_as<InstanceError>(
      "", [&] { return parse_instance_document(io_detail::parse_json_text(json_text), base_dir); });
}

Instance read_instance_file(const std::filesystem::path& file) {
  const std::string text = rethrow_as<InstanceError>("", [&] { return read_text(file); });
  return rethrow_as<InstanceError>(file.string() + ": ", [&] {
    return parse_instance_document(io_detail::parse_json_text(text), file.parent_path());
  });
}

std::string instance_to_json(const Instance& instance, const InstanceWriteOptions& options) {
  ordered_json document;
  document["workspace"] = {{"min", to_json(instance.workspace.min)},
                           {"max", to_json(instance.workspace.max)}};
  document["obstacles"] = ordered_json::array();
  for (const Obstacle& obstacle : instance.obstacles) {
    document["obstacles"].push_back(obstacle_to_json(obstacle));
  }
  if (instance.octomap) {
    if (options.octomap_file.empty()) {
      throw InstanceError("octomap: the instance has a map but no octomap_file to refer to it");
    }
    document["octomap"] = options.octomap_file;
  }
  document["agent_radius"] = instance.agent_radius;
  document["target_radius"] = instance.target_radius;
  document["travel_distance"] = instance.travel_distance;
  document["agents"] = ordered_json::array();
  for (const AgentTask& agent : instance.agents) document["agents"].push_back(agent_to_json(agent));
  if (!instance.moving_obstacles.empty()) {
    document["moving_obstacles"] = ordered_json::array();
    for (const auto& moving : instance.moving_obstacles) {
      document["moving_obstacles"].push_back(moving_obstacle_to_json(moving));
    }
    document["prediction_horizon"] = instance.prediction_horizon;
  }
  if (!instance.moving_obstacles.empty() || instance.max_acceleration > 0) {
    document["step_duration"] = instance.step_duration;
  }
  document["max_acceleration"] = instance.max_acceleration;  // 0 too: the default is not 0
  return io_detail::format_json(document);
}

void write_instance_file(const Instance& instance, const std::filesystem::path& file,
                         const InstanceWriteOptions& options) {
  write_text_file(file, instance_to_json(instance, options));
}

std::string solution_to_json(const Instance& instance, const PlanResult& result) {
  const bool solved = result.status == PlanStatus::solved;
  // Unsolved results have no meaningful first-solution time or costs: null, not a fake 0.
  const auto when_solved = [solved](const auto& value) {
    return solved ? ordered_json(value) : ordered_json(nullptr);
  };
  ordered_json document;
  document["status"] = solved ? "solved" : "unsolved";
  document["agents"] = instance.agents.size();
  document["time_to_first_ms"] = when_solved(result.time_to_first_ms);
  document["elapsed_ms"] = result.elapsed_ms;
  document["soc"] = when_solved(solved ? sum_of_costs(result.paths) : 0);
  document["makespan"] = when_solved(solved ? makespan(result.paths) : 0);
  document["soc_lower_bound"] = sum_of_costs_lower_bound(instance);
  document["preprocess_ms"] = result.preprocess_ms;
  document["high_level_nodes"] = result.high_level_nodes;
  document["low_level_nodes"] = result.low_level_nodes;
  document["paths"] = paths_to_json(instance, result);
  return io_detail::format_json(document);
}

Solution parse_solution(std::string_view json_text) {
  return rethrow_as<SolutionError>(
      "", [&] { return parse_solution_document(io_detail::parse_json_text(json_text)); });
}

Solution read_solution_file(const std::filesystem::path& file) {
  const std::string text = rethrow_as<SolutionError>("", [&] { return read_text(file); });
  return rethrow_as<SolutionError>(file.string() + ": ", [&] {
    return parse_solution_document(io_detail::parse_json_text(text));
  });
}

void write_text_file(const std::filesystem::path& file, std::string_view text) {
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  if (stream.is_open()) stream.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!stream.is_open() || !stream.flush()) {
    throw std::runtime_error("cannot write '" + file.string() + "'");
  }
}

}  // namespace lf::planner
