// The static world's shapes, shared by the planner, the agents, the simulator and the clients:
// the workspace box and the obstacle solids of an instance or fleet file (docs/instance-format.md).
#pragma once

#include <Eigen/Core>
#include <variant>

namespace lf::world {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// An axis-aligned box; planar when min.z() == max.z(), then agents move in that plane and the
// "sphere inside W" constraint applies to x and y only.
struct Workspace {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  bool planar() const { return min.z() == max.z(); }
};

struct SphereObstacle {
  Vec3 center;
  double radius = 0;
};

// A vertical cylinder (axis along z) from z_min to z_max.
struct CylinderObstacle {
  Vec2 center;
  double radius = 0;
  double z_min = 0;
  double z_max = 0;
};

struct BoxObstacle {
  Vec3 min;
  Vec3 max;
};

using Obstacle = std::variant<SphereObstacle, CylinderObstacle, BoxObstacle>;

}  // namespace lf::world
