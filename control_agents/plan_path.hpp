// A plan's waypoints as a path in time: waypoint k at t0 + k dt, straight lines in between.
// Maths: piecewise-linear interpolation, clamped to the first and last waypoints.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

// When the last waypoint is due: t0 + (n - 1) dt.
fleet::TimeNs plan_end_time(const fleet::PlanMessage& plan);

class PlanPath {
 public:
  PlanPath() = default;
  // The plan must have at least one waypoint and dt > 0 (see plan_validation.hpp).
  explicit PlanPath(const fleet::PlanMessage& plan);

  Eigen::Vector3d position_at(fleet::TimeNs t) const;
  fleet::TimeNs start_time() const { return t0_; }
  fleet::TimeNs end_time() const { return end_; }
  const Eigen::Vector3d& last_waypoint() const { return waypoints_.back(); }
  bool empty() const { return waypoints_.empty(); }

 private:
  std::vector<Eigen::Vector3d> waypoints_;
  fleet::TimeNs t0_ = 0;
  fleet::TimeNs end_ = 0;
  double dt_ = 1;
};

}  // namespace lf::control
