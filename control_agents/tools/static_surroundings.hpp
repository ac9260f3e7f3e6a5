// The static world a robot's safety filter keeps clear of: the fleet file's obstacles and map, and
// the workspace's walls, as the nearest points near the robot, a few per direction.
// Maths: nearest points of each solid (world/obstacle_distance.hpp); the points are thinned to
// the nearest one in each cone of directions, since a filter gains nothing from a second point
// of the same wall but pays for it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "control_agents/safety_filter.hpp"
#include "world/obstacle_distance.hpp"
#include "world/shapes.hpp"

namespace lf::control {

class StaticSurroundings {
 public:
  // Points farther than `range` from the robot's centre are left out. `map` may be null.
  StaticSurroundings(const world::Workspace& workspace,
                     const std::vector<world::Obstacle>& obstacles, const octomap::OcTree* map,
                     double range);

  // What a robot of `radius` at `p` keeps clear of, into `out` (cleared first): at most
  // kMaxPoints obstacle solids (spheres by their centre, cylinders by their axis, anything else
  // by its nearest point), plus one point per wall; the floor only when `with_floor` (a landing
  // multirotor goes down to it). Planar workspaces have no floor or ceiling.
  void near(const Eigen::Vector3d& p, double radius, bool with_floor,
            std::vector<SafetyObject>& out);

  static constexpr std::size_t kMaxPoints = 8;

 private:
  world::Workspace workspace_;
  bool planar_;
  double range_;
  world::ObstacleDistance distance_;
  std::vector<world::ObstacleDistance::Nearby> candidates_;
};

}  // namespace lf::control
