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
  if (spec_.kind == MovingShapeKind::cylinder) {
    // A cylinder's path is planar: its length must not count height changes.
    for (Eigen::Vector3d& point : spec_.waypoints) point.z() = 0.0;
  }
  for (std::size_t i = 0; i < spec_.waypoints.size(); ++i) {
    segment_lengths_.push_back((waypoint(i + 1) - waypoint(i)).norm());
    loop_length_ += segment_lengths_.back();
  }
}

const Eigen::Vector3d& ScriptedObstacle::waypoint(std::size_t i) const {
  return spec_.waypoints[i % spec_.waypoints.size()];
}

ScriptedObstacle::Place ScriptedObstacle::place_at(double elapsed) const {
  if (loop_length_ <= 0.0 || spec_.speed <= 0.0) return {};
  double remaining = std::fmod(spec_.speed * std::max(elapsed, 0.0), loop_length_);
  for (std::size_t segment = 0; segment < segment_lengths_.size(); ++segment) {
    if (remaining < segment_lengths_[segment]) return {segment, remaining};
    remaining -= segment_lengths_[segment];
  }
  return {};  // rounding put it at the loop's end, which is its start
}

Eigen::Vector3d ScriptedObstacle::centre_at(double elapsed) const {
  const Place place = place_at(elapsed);
  const double length = segment_lengths_[place.segment];
  if (length <= 0.0) return waypoint(place.segment);
  const Eigen::Vector3d& from = waypoint(place.segment);
  return from + (waypoint(place.segment + 1) - from) * (place.along / length);
}

Eigen::Vector3d ScriptedObstacle::velocity_at(double elapsed) const {
  if (loop_length_ <= 0.0) return Eigen::Vector3d::Zero();
  const Place place = place_at(elapsed);
  const double length = segment_lengths_[place.segment];
  if (length <= 0.0) return Eigen::Vector3d::Zero();
  return (waypoint(place.segment + 1) - waypoint(place.segment)) * (spec_.speed / length);
}

MovingShape ScriptedObstacle::shape_at(double elapsed) const {
  const Eigen::Vector3d centre = centre_at(elapsed);
  if (spec_.kind == MovingShapeKind::sphere) return planner::SphereObstacle{centre, spec_.radius};
  return planner::CylinderObstacle{centre.head<2>(), spec_.radius, spec_.z_min, spec_.z_max};
}

planner::MovingObstacle ScriptedObstacle::as_planner_obstacle(double elapsed) const {
  planner::MovingObstacle obstacle;
  obstacle.id = spec_.id;
  obstacle.velocity = velocity_at(elapsed);
  obstacle.shape = shape_at(elapsed);
  return obstacle;
}

}  // namespace lf::sim
