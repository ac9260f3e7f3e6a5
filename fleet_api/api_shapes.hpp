// Obstacle shapes as the TCP API carries them: sphere, vertical cylinder, axis-aligned box.
// Implements the "shape" object of report_obstacles; the fields mirror planner/instance.hpp.
#pragma once

#include <Eigen/Core>
#include <variant>

namespace lf::api {

struct SphereShape {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;  // > 0

  bool operator==(const SphereShape&) const = default;
};

// A vertical cylinder (axis along z) from z_min to z_max.
struct CylinderShape {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0;  // > 0
  double z_min = 0;
  double z_max = 0;  // >= z_min

  bool operator==(const CylinderShape&) const = default;
};

struct BoxShape {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  // each axis >= that of min

  bool operator==(const BoxShape&) const = default;
};

using ObstacleShape = std::variant<SphereShape, CylinderShape, BoxShape>;

}  // namespace lf::api
