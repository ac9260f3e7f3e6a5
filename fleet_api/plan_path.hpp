// A plan's waypoints as the curve a robot flies: the quadratic B-spline of the waypoints
// (world/plan_reference.hpp, the definition the planner plans with), from half a step before t0 at
// the plan's start velocity, to rest at the last waypoint half a step after it is due.
// It lives with the wire contracts because it is what a PlanMessage means: the agents track it
// and the simulator's tracking monitor measures against it, and neither may include the other.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fleet_api/robot_messages.hpp"

namespace lf::fleet {

// When the last waypoint is due: t0 + (n - 1) dt.
TimeNs plan_end_time(const PlanMessage& plan);
// When the curve comes to rest at the last waypoint: half a step later.
TimeNs plan_rest_time(const PlanMessage& plan);

class PlanPath {
 public:
  PlanPath() = default;
  // The plan must have at least one waypoint and dt > 0 (see plan_validation.hpp).
  explicit PlanPath(const PlanMessage& plan);

  // Before the curve begins, it is extrapolated back at the start velocity; after it rests, it
  // stays at the last waypoint.
  Eigen::Vector3d position_at(TimeNs t) const;
  Eigen::Vector3d velocity_at(TimeNs t) const;      // m/s
  Eigen::Vector3d acceleration_at(TimeNs t) const;  // m/s^2, constant over each piece
  TimeNs start_time() const { return t0_; }
  TimeNs end_time() const { return end_; }
  const Eigen::Vector3d& last_waypoint() const { return points_.back(); }
  bool empty() const { return points_.empty(); }

 private:
  struct Where {
    std::size_t piece;  // control points piece, piece + 1, piece + 2
    double u;           // in [0, 1]
    bool inside;        // false: before the curve begins or after it rests
    double early = 0;   // seconds before the curve begins
  };
  Where locate(TimeNs t) const;

  std::vector<Eigen::Vector3d> points_;  // w_{-1}, the waypoints, w_K again
  Eigen::Vector3d start_velocity_ = Eigen::Vector3d::Zero();
  TimeNs t0_ = 0;
  TimeNs end_ = 0;
  double dt_ = 1;
};

}  // namespace lf::fleet
