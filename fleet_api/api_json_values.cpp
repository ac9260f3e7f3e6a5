#include "fleet_api/api_json_values.hpp"

namespace lf::api {

using nlohmann::ordered_json;

ordered_json to_json(const Eigen::Vector3d& point) {
  return ordered_json::array({point.x(), point.y(), point.z()});
}

ordered_json to_json(const Eigen::Vector2d& point) {
  return ordered_json::array({point.x(), point.y()});
}

ordered_json to_json(const ObstacleShape& shape) {
  struct Writer {
    ordered_json operator()(const SphereShape& sphere) const {
      return {{"type", "sphere"}, {"center", to_json(sphere.center)}, {"radius", sphere.radius}};
    }
    ordered_json operator()(const CylinderShape& cylinder) const {
      return {{"type", "cylinder"},
              {"center", to_json(cylinder.center)},
              {"radius", cylinder.radius},
              {"z", ordered_json::array({cylinder.z_min, cylinder.z_max})}};
    }
    ordered_json operator()(const BoxShape& box) const {
      return {{"type", "box"}, {"min", to_json(box.min)}, {"max", to_json(box.max)}};
    }
  };
  return std::visit(Writer{}, shape);
}

std::string dump_line(const ordered_json& message) {
  return message.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

}  // namespace lf::api
