#include "control_agents/safety_scene.hpp"

#include <algorithm>
#include <numeric>

namespace lf::control {

NearestPoint nearest_point(const fleet::ObstacleState& obstacle, const Eigen::Vector3d& centre,
                           const Eigen::Vector3d& p, double radius) {
  switch (obstacle.shape) {
    case fleet::ObstacleShape::sphere:
      return {centre, radius + obstacle.radius};
    case fleet::ObstacleShape::cylinder: {
      // z_min and z_max are absolute; a moving cylinder's heights stay where they were.
      if (p.z() >= obstacle.z_min && p.z() <= obstacle.z_max)
        return {Eigen::Vector3d(centre.x(), centre.y(), p.z()), radius + obstacle.radius, false,
                true};
      Eigen::Vector2d radial = p.head<2>() - centre.head<2>();
      const double off_axis = radial.norm();
      if (off_axis > obstacle.radius) radial *= obstacle.radius / off_axis;
      const double z = std::clamp(p.z(), obstacle.z_min, obstacle.z_max);
      return {Eigen::Vector3d(centre.x() + radial.x(), centre.y() + radial.y(), z), radius, true};
    }
    case fleet::ObstacleShape::box: {
      const Eigen::Vector3d low = centre - obstacle.half_extents;
      const Eigen::Vector3d high = centre + obstacle.half_extents;
      return {p.cwiseMax(low).cwiseMin(high), radius, true};
    }
  }
  return {centre, radius};
}

bool taken_for_person(const fleet::ObstacleState& obstacle) {
  return obstacle.shape != fleet::ObstacleShape::box && obstacle.velocity.squaredNorm() > 0;
}

double SafetyScene::age(fleet::TimeNs stamp, fleet::TimeNs now) const {
  return std::clamp(fleet::seconds(now - stamp), 0.0, options_.max_extrapolation);
}

void SafetyScene::add_neighbour(const NeighbourState& n, const Eigen::Vector3d& position,
                                double radius, fleet::TimeNs now) {
  const double late = fleet::seconds(now - n.stamp);
  const double t = age(n.stamp, now);
  SafetyObject object;
  object.kind = SafetyObjectKind::robot;
  object.braking = n.braking;
  object.clearance = radius + n.radius + n.uncertainty + 0.5 * n.acceleration * t * t;
  object.point = n.position + n.velocity * t;
  if (late > options_.max_extrapolation) {
    // Its agent is silent: it is held where it was carried to, like a surface (its own filter
    // brakes it when it hears no server either).
    object.kind = SafetyObjectKind::surface;
  } else {
    object.velocity = n.velocity;
  }
  objects_.push_back(object);
  gaps_.push_back((object.point - position).norm() - object.clearance);
}

void SafetyScene::add_obstacle(const fleet::ObstacleState& o, const Eigen::Vector3d& position,
                               double radius, fleet::TimeNs now) {
  const bool moves = taken_for_person(o);
  // Not reported for longer than max_extrapolation (the server is silent), a moving one is left
  // out: where it went is unknown, a guess would push robots away from nothing, and a robot
  // that has stopped cannot be at fault.
  if (moves && fleet::seconds(now - o.stamp) > options_.max_extrapolation) return;
  const double t = age(o.stamp, now);
  const Eigen::Vector3d centre = moves ? Eigen::Vector3d(o.center + o.velocity * t) : o.center;
  const NearestPoint nearest = nearest_point(o, centre, position, radius);
  SafetyObject object;
  object.kind = moves ? SafetyObjectKind::person : SafetyObjectKind::surface;
  object.point = nearest.point;
  object.slides = nearest.slides;
  object.upright_axis = nearest.upright_axis;
  object.velocity = moves ? o.velocity : Eigen::Vector3d::Zero();
  object.clearance = nearest.clearance + (moves ? 0.5 * options_.person_acceleration * t * t : 0);
  // Seen t ago, it may have turned towards the robot by as much as its acceleration allows.
  object.speed_uncertainty = moves ? options_.person_acceleration * t : 0;
  objects_.push_back(object);
  gaps_.push_back((object.point - position).norm() - object.clearance);
}

std::span<const SafetyObject> SafetyScene::build(const std::string& robot,
                                                 const Eigen::Vector3d& position, double radius,
                                                 fleet::TimeNs now,
                                                 std::span<const NeighbourState> neighbours,
                                                 std::span<const fleet::ObstacleState> obstacles,
                                                 std::span<const SafetyObject> statics) {
  objects_.clear();
  gaps_.clear();
  for (const NeighbourState& n : neighbours)
    if (n.robot != robot) add_neighbour(n, position, radius, now);
  for (const fleet::ObstacleState& o : obstacles) add_obstacle(o, position, radius, now);
  for (const SafetyObject& s : statics) {
    objects_.push_back(s);
    gaps_.push_back((s.point - position).norm() - s.clearance);
  }
  if (objects_.size() > kMaxSafetyObjects) {
    std::vector<std::size_t> order(objects_.size());
    std::iota(order.begin(), order.end(), 0);
    std::nth_element(order.begin(), order.begin() + kMaxSafetyObjects, order.end(),
                     [&](std::size_t a, std::size_t b) { return gaps_[a] < gaps_[b]; });
    order.resize(kMaxSafetyObjects);
    std::vector<SafetyObject> nearest;
    nearest.reserve(order.size());
    for (std::size_t i : order) nearest.push_back(objects_[i]);
    objects_.swap(nearest);
  }
  return objects_;
}

}  // namespace lf::control
