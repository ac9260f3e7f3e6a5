#include "sim_fleet/scripted_obstacle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace lf::sim {

ScriptedObstacle::ScriptedObstacle(ScriptedObstacleSpec spec) : spec_(std::move(spec)) {
  const std::string where = std::string("scripted obstacle '").append(spec_.id).append("': ");
  if (spec_.id.empty()) throw std::invalid_argument("scripted obstacle: empty id");
  if (spec_.waypoints.empty()) throw std::invalid_argument(where + "no waypoints");
  if (!(spec_.radius > 0.0)) throw std::invalid_argument(where + "radius must be positive");
  if (!(spec_.speed >= 0.0)) throw std::invalid_argument(where + "speed must not be negative");
  if (!(spec_.max_acceleration >= 0.0))
    throw std::invalid_argument(where + "max_acceleration must not be negative");
  if (spec_.kind == MovingShapeKind::cylinder) {
    // A cylinder's path is planar: its length must not count height changes.
    for (Eigen::Vector3d& point : spec_.waypoints) point.z() = 0.0;
  }
  const std::size_t n = spec_.waypoints.size();
  std::vector<double> lengths;
  std::vector<double> turn_cosines;
  for (std::size_t i = 0; i < n; ++i) {
    lengths.push_back((waypoint(i + 1) - waypoint(i)).norm());
    const Eigen::Vector3d in = waypoint(i) - waypoint(i + n - 1);
    const Eigen::Vector3d out = waypoint(i + 1) - waypoint(i);
    const double norms = in.norm() * out.norm();
    turn_cosines.push_back(norms > 0 ? in.dot(out) / norms : 1.0);
  }
  const std::vector<double> corners =
      corner_speeds(lengths, turn_cosines, spec_.speed, spec_.max_acceleration);
  for (std::size_t i = 0; i < n; ++i) {
    legs_.emplace_back(lengths[i], corners[i], corners[(i + 1) % n], spec_.speed,
                       spec_.max_acceleration);
    loop_duration_ += legs_.back().duration();
  }
}

const Eigen::Vector3d& ScriptedObstacle::waypoint(std::size_t i) const {
  return spec_.waypoints[i % spec_.waypoints.size()];
}

ScriptedObstacle::Place ScriptedObstacle::place_at(double elapsed) const {
  if (!(loop_duration_ > 0.0)) return {};
  double remaining = std::fmod(std::max(elapsed, 0.0), loop_duration_);
  for (std::size_t leg = 0; leg < legs_.size(); ++leg) {
    const WalkingLeg& walking = legs_[leg];
    if (remaining < walking.duration())
      return {leg, walking.distance_at(remaining), walking.speed_at(remaining)};
    remaining -= walking.duration();
  }
  return {};  // rounding put it at the loop's end, which is its start
}

Eigen::Vector3d ScriptedObstacle::centre_at(double elapsed) const {
  const Place place = place_at(elapsed);
  const double length = legs_[place.leg].length();
  if (length <= 0.0) return waypoint(place.leg);
  const Eigen::Vector3d& from = waypoint(place.leg);
  return from + (waypoint(place.leg + 1) - from) * (place.along / length);
}

Eigen::Vector3d ScriptedObstacle::velocity_at(double elapsed) const {
  const Place place = place_at(elapsed);
  const double length = legs_[place.leg].length();
  if (length <= 0.0) return Eigen::Vector3d::Zero();
  return (waypoint(place.leg + 1) - waypoint(place.leg)) * (place.speed / length);
}

MovingShape ScriptedObstacle::shape_at(double elapsed) const {
  const Eigen::Vector3d centre = centre_at(elapsed);
  if (spec_.kind == MovingShapeKind::sphere) return world::SphereObstacle{centre, spec_.radius};
  return world::CylinderObstacle{centre.head<2>(), spec_.radius, spec_.z_min, spec_.z_max};
}

MovingObstacleSighting ScriptedObstacle::sighting_at(double elapsed) const {
  return {spec_.id, shape_at(elapsed), velocity_at(elapsed)};
}

}  // namespace lf::sim
