#include "sim_fleet/footprint_clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lf::sim {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

bool overlaps(double low, double high, const HeightBand& band) {
  return high >= band.z_min && low <= band.z_max;
}

double point_rectangle_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& min,
                                const Eigen::Vector2d& max) {
  const Eigen::Vector2d outside = (min - p).cwiseMax(p - max).cwiseMax(0.0);
  return outside.norm();
}

// Liang-Barsky: whether segment a-b has a point inside the closed rectangle.
bool segment_meets_rectangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  const Eigen::Vector2d d = b - a;
  double enter = 0, leave = 1;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (a[axis] < min[axis] || a[axis] > max[axis]) return false;
      continue;
    }
    double t0 = (min[axis] - a[axis]) / d[axis], t1 = (max[axis] - a[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return false;
  }
  return true;
}

// Two disjoint convex sets are closest at a vertex of one of them.
double segment_rectangle_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                  const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  if (segment_meets_rectangle(a, b, min, max)) return 0;
  const std::array<Eigen::Vector2d, 4> corners = {min, Eigen::Vector2d(max.x(), min.y()), max,
                                                  Eigen::Vector2d(min.x(), max.y())};
  double distance =
      std::min(point_rectangle_distance(a, min, max), point_rectangle_distance(b, min, max));
  for (const Eigen::Vector2d& corner : corners) {
    distance = std::min(distance, point_segment_distance(corner, a, b));
  }
  return distance;
}

}  // namespace

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length_squared = d.squaredNorm();
  const double t = length_squared > 0 ? std::clamp((p - a).dot(d) / length_squared, 0.0, 1.0) : 0;
  return (a + t * d - p).norm();
}

double footprint_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          const world::Obstacle& obstacle, const HeightBand& band) {
  if (const auto* sphere = std::get_if<world::SphereObstacle>(&obstacle)) {
    const double z = sphere->center.z();
    if (!overlaps(z - sphere->radius, z + sphere->radius, band)) return kNone;
    return std::max(0.0, point_segment_distance(sphere->center.head<2>(), a, b) - sphere->radius);
  }
  if (const auto* cylinder = std::get_if<world::CylinderObstacle>(&obstacle)) {
    if (!overlaps(cylinder->z_min, cylinder->z_max, band)) return kNone;
    return std::max(0.0, point_segment_distance(cylinder->center, a, b) - cylinder->radius);
  }
  const auto& box = std::get<world::BoxObstacle>(obstacle);
  if (!overlaps(box.min.z(), box.max.z(), band)) return kNone;
  return segment_rectangle_distance(a, b, box.min.head<2>(), box.max.head<2>());
}

double footprint_clearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const std::vector<world::Obstacle>& obstacles, const HeightBand& band) {
  double clearance = kNone;
  for (const world::Obstacle& obstacle : obstacles) {
    clearance = std::min(clearance, footprint_distance(a, b, obstacle, band));
  }
  return clearance;
}

}  // namespace lf::sim
