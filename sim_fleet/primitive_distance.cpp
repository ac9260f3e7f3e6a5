#include "sim_fleet/primitive_distance.hpp"

#include <algorithm>
#include <variant>

namespace lf::sim {
namespace {

// Distance of a solid built from per-axis "outside" amounts (negative when inside on that axis):
// the Euclidean norm of the positive parts outside, the largest (least negative) amount inside.
template <int N>
double combine_axes(const Eigen::Matrix<double, N, 1>& outside) {
  const double exterior = outside.cwiseMax(0.0).norm();
  const double interior = std::min(outside.maxCoeff(), 0.0);
  return exterior + interior;
}

}  // namespace

double signed_distance(const Eigen::Vector3d& point, const world::SphereObstacle& sphere) {
  return (point - sphere.center).norm() - sphere.radius;
}

double signed_distance(const Eigen::Vector3d& point, const world::CylinderObstacle& cylinder) {
  const double radial = (point.head<2>() - cylinder.center).norm() - cylinder.radius;
  const double axial = std::max(cylinder.z_min - point.z(), point.z() - cylinder.z_max);
  return combine_axes<2>(Eigen::Vector2d(radial, axial));
}

double signed_distance(const Eigen::Vector3d& point, const world::BoxObstacle& box) {
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  const Eigen::Vector3d half_extent = 0.5 * (box.max - box.min);
  return combine_axes<3>(Eigen::Vector3d((point - centre).cwiseAbs() - half_extent));
}

double signed_distance(const Eigen::Vector3d& point, const world::Obstacle& obstacle) {
  return std::visit([&](const auto& shape) { return signed_distance(point, shape); }, obstacle);
}

}  // namespace lf::sim
