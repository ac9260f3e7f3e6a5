// Signed point-to-surface distance of spheres, vertical cylinders and boxes (negative inside),
// written apart from the planner's geometry so the ground-truth monitor shares none of its bugs.
#pragma once

#include <Eigen/Core>

#include "world/shapes.hpp"

namespace lf::sim {

double signed_distance(const Eigen::Vector3d& point, const world::SphereObstacle& sphere);
double signed_distance(const Eigen::Vector3d& point, const world::CylinderObstacle& cylinder);
double signed_distance(const Eigen::Vector3d& point, const world::BoxObstacle& box);
double signed_distance(const Eigen::Vector3d& point, const world::Obstacle& obstacle);

}  // namespace lf::sim
