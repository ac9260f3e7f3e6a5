// Signed point-to-surface distance of spheres, vertical cylinders and boxes (negative inside),
// written apart from the planner's geometry so the ground-truth monitor shares none of its bugs.
#pragma once

#include <Eigen/Core>

#include "planner/instance.hpp"

namespace lf::sim {

double signed_distance(const Eigen::Vector3d& point, const planner::SphereObstacle& sphere);
double signed_distance(const Eigen::Vector3d& point, const planner::CylinderObstacle& cylinder);
double signed_distance(const Eigen::Vector3d& point, const planner::BoxObstacle& box);
double signed_distance(const Eigen::Vector3d& point, const planner::Obstacle& obstacle);

}  // namespace lf::sim
