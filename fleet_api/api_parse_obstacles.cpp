// Parsers of report_obstacles and remove_obstacles.
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_parsers.hpp"

namespace lf::api::detail {
namespace {

SphereShape parse_sphere(const ObjectFields& fields) {
  SphereShape sphere;
  sphere.center = vector3(fields.required("center"), fields.path_of("center"));
  sphere.radius = positive_number(fields.required("radius"), fields.path_of("radius"));
  return sphere;
}

CylinderShape parse_cylinder(const ObjectFields& fields) {
  CylinderShape cylinder;
  cylinder.center = vector2(fields.required("center"), fields.path_of("center"));
  cylinder.radius = positive_number(fields.required("radius"), fields.path_of("radius"));
  const Eigen::Vector2d z = vector2(fields.required("z"), fields.path_of("z"));
  if (z[1] < z[0]) fail(element(fields.path_of("z"), 1), "must not be less than z[0]");
  cylinder.z_min = z[0];
  cylinder.z_max = z[1];
  return cylinder;
}

BoxShape parse_box(const ObjectFields& fields) {
  BoxShape box;
  box.min = vector3(fields.required("min"), fields.path_of("min"));
  box.max = vector3(fields.required("max"), fields.path_of("max"));
  for (int axis = 0; axis < 3; ++axis) {
    if (box.max[axis] < box.min[axis]) {
      fail(element(fields.path_of("max"), axis),
           std::string("must not be less than ").append(element("min", axis)));
    }
  }
  return box;
}

std::string shape_type(const json& value, const std::string& where) {
  if (!value.is_object()) {
    fail(where, std::string("expected an object, got ").append(describe(value)));
  }
  const auto type = value.find("type");
  const std::string type_path = member(where, "type");
  if (type == value.end()) fail(type_path, "missing required field");
  if (!type->is_string() || (*type != "sphere" && *type != "cylinder" && *type != "box")) {
    fail(type_path, std::string("expected sphere, cylinder or box, got ").append(describe(*type)));
  }
  return type->get<std::string>();
}

ObstacleShape parse_shape(const json& value, const std::string& where) {
  const std::string type = shape_type(value, where);
  if (type == "sphere")
    return parse_sphere(ObjectFields(value, where, {"type", "center", "radius"}));
  if (type == "cylinder") {
    return parse_cylinder(ObjectFields(value, where, {"type", "center", "radius", "z"}));
  }
  return parse_box(ObjectFields(value, where, {"type", "min", "max"}));
}

ObstacleReport parse_obstacle(const json& value, const std::string& where) {
  const ObjectFields fields(value, where, {"id", "shape", "velocity", "ttl_ms"});
  ObstacleReport obstacle;
  obstacle.id = object_id(fields.required("id"), fields.path_of("id"));
  obstacle.shape = parse_shape(fields.required("shape"), fields.path_of("shape"));
  if (const json* velocity = fields.optional("velocity")) {
    // The planner predicts moving spheres and cylinders only (planner::MovingObstacle).
    if (std::holds_alternative<BoxShape>(obstacle.shape)) {
      fail(fields.path_of("velocity"),
           "a box cannot move (moving obstacles are spheres or cylinders)");
    }
    obstacle.velocity = vector3(*velocity, fields.path_of("velocity"));
  }
  if (const json* ttl = fields.optional("ttl_ms")) {
    obstacle.ttl_ms = integer_in_range(*ttl, fields.path_of("ttl_ms"), 1, kMaxObstacleTtlMs);
  }
  return obstacle;
}

}  // namespace

ReportObstaclesRequest parse_report_obstacles(const json& request) {
  const ObjectFields fields = request_fields(request, {"obstacles"});
  const json& obstacles = bounded_list(fields.required("obstacles"), "obstacles");
  ReportObstaclesRequest report;
  report.obstacles.reserve(obstacles.size());
  UniqueNames ids("obstacles");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string at = element("obstacles", i);
    const ObstacleReport& obstacle =
        report.obstacles.emplace_back(parse_obstacle(obstacles[i], at));
    ids.add(obstacle.id, i, member(at, "id"));
  }
  return report;
}

RemoveObstaclesRequest parse_remove_obstacles(const json& request) {
  const ObjectFields fields = request_fields(request, {"ids"});
  return RemoveObstaclesRequest{object_id_list(fields.required("ids"), "ids")};
}

}  // namespace lf::api::detail
