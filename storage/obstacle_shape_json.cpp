#include "storage/obstacle_shape_json.hpp"

#include "storage/record_validation.hpp"
#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

using nlohmann::json;

template <int N>
json to_array(const Eigen::Matrix<double, N, 1>& v) {
  json array = json::array();
  for (int i = 0; i < N; ++i) array.push_back(v[i]);
  return array;
}

const json& member(const json& object, const char* name, const std::string& field) {
  const auto found = object.find(name);
  if (found == object.end()) {
    throw InvalidRecord(std::string(field).append(".").append(name), "missing");
  }
  return *found;
}

double number(const json& object, const char* name, const std::string& field) {
  const json& value = member(object, name, field);
  if (!value.is_number()) {
    throw InvalidRecord(std::string(field).append(".").append(name), "not a number");
  }
  return value.get<double>();
}

template <int N>
Eigen::Matrix<double, N, 1> vector(const json& object, const char* name, const std::string& field) {
  const json& value = member(object, name, field);
  if (!value.is_array() || value.size() != N) {
    throw InvalidRecord(
        std::string(field).append(".").append(name),
        std::string("not an array of ").append(std::to_string(N)).append(" numbers"));
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    if (!value[i].is_number()) {
      throw InvalidRecord(std::string(field).append(".").append(name), "not all numbers");
    }
    v[i] = value[i].get<double>();
  }
  return v;
}

ObstacleShape parse(std::string_view kind, const json& p, const std::string& field) {
  if (kind == "sphere") {
    return SphereShape{.center = vector<3>(p, "center", field),
                       .radius = number(p, "radius", field)};
  }
  if (kind == "cylinder") {
    return CylinderShape{.center = vector<2>(p, "center", field),
                         .radius = number(p, "radius", field),
                         .z_min = number(p, "z_min", field),
                         .z_max = number(p, "z_max", field)};
  }
  if (kind == "box") {
    return BoxShape{.min = vector<3>(p, "min", field), .max = vector<3>(p, "max", field)};
  }
  throw InvalidRecord(
      std::string(field).append(".kind"),
      std::string("unknown shape '").append(kind).append("' (expected sphere, cylinder or box)"));
}

}  // namespace

nlohmann::json shape_parameters(const ObstacleShape& shape) {
  if (const auto* sphere = std::get_if<SphereShape>(&shape)) {
    return {{"center", to_array(sphere->center)}, {"radius", sphere->radius}};
  }
  if (const auto* cylinder = std::get_if<CylinderShape>(&shape)) {
    return {{"center", to_array(cylinder->center)},
            {"radius", cylinder->radius},
            {"z_min", cylinder->z_min},
            {"z_max", cylinder->z_max}};
  }
  const auto& box = std::get<BoxShape>(shape);
  return {{"min", to_array(box.min)}, {"max", to_array(box.max)}};
}

ObstacleShape shape_from_parameters(std::string_view kind, const nlohmann::json& parameters,
                                    const std::string& field) {
  if (!parameters.is_object()) throw InvalidRecord(field, "parameters are not a JSON object");
  ObstacleShape shape = parse(kind, parameters, field);
  validate(shape, field);
  return shape;
}

}  // namespace lf::storage
