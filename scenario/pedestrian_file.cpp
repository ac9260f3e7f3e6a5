#include "scenario/pedestrian_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base/json_fields.hpp"
#include "fleet_api/api_limits.hpp"

namespace lf::scenario {
namespace {

using nlohmann::json;

constexpr const char* kFields = "id, shape, radius, z, waypoints, speed, max_acceleration";

[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw std::invalid_argument(std::string(field).append(": ").append(why));
}

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string got(const json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37).append("...");
  return std::string(", got ").append(text);
}

const json& required(const json& object, const std::string& where, const char* key) {
  const auto found = object.find(key);
  if (found == object.end()) fail(base::fields::member(where, key), "missing");
  return *found;
}

double number_in(const json& value, const std::string& field, double min, double max,
                 const char* unit) {
  const std::string range = std::string("expected a number from ")
                                .append(number_text(min))
                                .append(" to ")
                                .append(number_text(max))
                                .append(unit);
  if (!value.is_number()) fail(field, range + got(value));
  const double number = value.get<double>();
  if (!std::isfinite(number) || number < min || number > max) fail(field, range + got(value));
  return number;
}

double finite_number(const json& value, const std::string& field) {
  const double number = value.is_number() ? value.get<double>() : NAN;
  if (!std::isfinite(number)) fail(field, std::string("expected a finite number") + got(value));
  return number;
}

std::string parse_id(const json& value, const std::string& field) {
  if (!value.is_string() || !valid_obstacle_id(value.get<std::string>())) {
    fail(field, std::string("expected an obstacle id (1 to ")
                        .append(std::to_string(api::kMaxObjectIdLength))
                        .append(" characters of A-Z a-z 0-9 _ . -)") +
                    got(value));
  }
  return value.get<std::string>();
}

MovingShapeKind parse_shape(const json& value, const std::string& field) {
  if (value == "cylinder") return MovingShapeKind::cylinder;
  if (value == "sphere") return MovingShapeKind::sphere;
  fail(field, std::string("expected \"cylinder\" or \"sphere\"") + got(value));
}

void check_inside(const Eigen::Vector3d& point, const std::string& field,
                  const world::Workspace& workspace, bool check_z) {
  const char* axes = "xyz";
  for (int axis = 0; axis < (check_z ? 3 : 2); ++axis) {
    if (point[axis] < workspace.min[axis] || point[axis] > workspace.max[axis]) {
      fail(field, std::string(1, axes[axis])
                      .append(" = ")
                      .append(number_text(point[axis]))
                      .append(" is outside the workspace [")
                      .append(number_text(workspace.min[axis]))
                      .append(", ")
                      .append(number_text(workspace.max[axis]))
                      .append("]"));
    }
  }
}

// [x, y, z]; cylinders may leave out z (they walk on the floor).
Eigen::Vector3d parse_waypoint(const json& value, const std::string& field, MovingShapeKind kind) {
  const bool planar_ok = kind == MovingShapeKind::cylinder;
  const std::size_t size = value.is_array() ? value.size() : 0;
  if (size != 3 && !(planar_ok && size == 2)) {
    fail(field, std::string(planar_ok ? "expected [x, y, z] or [x, y]" : "expected [x, y, z]") +
                    got(value));
  }
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (std::size_t axis = 0; axis < size; ++axis) {
    point[static_cast<int>(axis)] = finite_number(
        value[axis], std::string(field).append("[").append(std::to_string(axis)).append("]"));
  }
  return point;
}

std::vector<Eigen::Vector3d> parse_waypoints(const json& value, const std::string& field,
                                             MovingShapeKind kind,
                                             const world::Workspace& workspace) {
  if (!value.is_array() || value.empty() || value.size() > kMaxPedestrianWaypoints) {
    fail(field, std::string("expected 1 to ")
                        .append(std::to_string(kMaxPedestrianWaypoints))
                        .append(" waypoints [x, y, z]") +
                    got(value));
  }
  const bool check_z = kind == MovingShapeKind::sphere && !workspace.planar();
  std::vector<Eigen::Vector3d> points;
  for (std::size_t k = 0; k < value.size(); ++k) {
    const std::string where = std::string(field).append("[").append(std::to_string(k)).append("]");
    points.push_back(parse_waypoint(value[k], where, kind));
    check_inside(points.back(), where, workspace, check_z);
  }
  return points;
}

void parse_height(const json& value, const std::string& field, ScriptedObstacleSpec& spec) {
  if (!value.is_array() || value.size() != 2)
    fail(field, std::string("expected [z_min, z_max]") + got(value));
  spec.z_min = finite_number(value[0], field + "[0]");
  spec.z_max = finite_number(value[1], field + "[1]");
  if (spec.z_max < spec.z_min) fail(field + "[1]", "must not be less than z[0]");
}

void check_fields(const json& entry, const std::string& where) {
  static constexpr std::array<const char*, 7> known = {"id",    "shape",     "radius",          "z",
                                                       "speed", "waypoints", "max_acceleration"};
  for (const auto& [key, value] : entry.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      fail(base::fields::member(where, key),
           std::string("unknown field (expected ").append(kFields).append(")"));
    }
  }
}

ScriptedObstacleSpec parse_pedestrian(const json& entry, const std::string& where,
                                      const world::Workspace& workspace) {
  if (!entry.is_object())
    fail(where, std::string("expected an object {") + kFields + "}" + got(entry));
  check_fields(entry, where);
  ScriptedObstacleSpec spec;
  spec.id = parse_id(required(entry, where, "id"), where + ".id");
  if (entry.contains("shape")) spec.kind = parse_shape(entry["shape"], where + ".shape");
  if (entry.contains("radius")) {
    spec.radius = number_in(entry["radius"], where + ".radius", 0, kMaxPedestrianRadius, " m");
    if (!(spec.radius > 0)) fail(where + ".radius", "must be positive" + got(entry["radius"]));
  }
  spec.z_min = workspace.min.z();
  spec.z_max = workspace.min.z() + kPedestrianHeight;
  if (entry.contains("z")) {
    if (spec.kind == MovingShapeKind::sphere) {
      fail(where + ".z", "only for cylinders (a sphere's height is its waypoints' z)");
    }
    parse_height(entry["z"], where + ".z", spec);
  }
  spec.waypoints = parse_waypoints(required(entry, where, "waypoints"), where + ".waypoints",
                                   spec.kind, workspace);
  spec.speed =
      number_in(required(entry, where, "speed"), where + ".speed", 0, kMaxPedestrianSpeed, " m/s");
  if (entry.contains("max_acceleration")) {
    spec.max_acceleration = number_in(entry["max_acceleration"], where + ".max_acceleration", 0,
                                      kMaxPedestrianAcceleration, " m/s^2");
  }
  return spec;
}

}  // namespace

bool valid_obstacle_id(const std::string& id) {
  return !id.empty() && id.size() <= api::kMaxObjectIdLength &&
         std::all_of(id.begin(), id.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
         });
}

std::vector<ScriptedObstacleSpec> parse_pedestrians(const json& document,
                                                    const world::Workspace& workspace) {
  if (!document.is_object()) {
    throw std::invalid_argument(std::string("expected {\"pedestrians\": [...]}") + got(document));
  }
  for (const auto& [key, value] : document.items()) {
    if (key != "pedestrians")
      fail(base::fields::member("", key), "unknown field (expected pedestrians)");
  }
  if (!document.contains("pedestrians")) fail("pedestrians", "missing");
  const json& list = document["pedestrians"];
  if (!list.is_array() || list.empty() || list.size() > api::kMaxListEntries) {
    fail("pedestrians", std::string("expected 1 to ")
                                .append(std::to_string(api::kMaxListEntries))
                                .append(" pedestrians") +
                            got(list));
  }
  std::vector<ScriptedObstacleSpec> pedestrians;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = std::string("pedestrians[").append(std::to_string(i)).append("]");
    pedestrians.push_back(parse_pedestrian(list[i], where, workspace));
    if (!ids.insert(pedestrians.back().id).second) {
      fail(where + ".id", std::string("\"").append(pedestrians.back().id).append("\" repeats"));
    }
  }
  return pedestrians;
}

std::vector<ScriptedObstacleSpec> read_pedestrians_file(const std::string& path,
                                                        const world::Workspace& workspace) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::invalid_argument(std::string(path).append(": cannot read"));
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& error) {
    throw std::invalid_argument(
        std::string(path).append(": not valid JSON: ").append(error.what()));
  }
  try {
    return parse_pedestrians(document, workspace);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string(path).append(": ").append(error.what()));
  }
}

}  // namespace lf::scenario
