#include "fleet_api/plan_path.hpp"

#include <algorithm>
#include <cmath>

#include "world/plan_reference.hpp"

namespace lf::fleet {

TimeNs plan_end_time(const PlanMessage& plan) {
  const auto steps = static_cast<double>(std::max<std::size_t>(plan.waypoints.size(), 1) - 1);
  return plan.t0 + nanoseconds(plan.dt * steps);
}

TimeNs plan_rest_time(const PlanMessage& plan) {
  return plan_end_time(plan) + nanoseconds(plan.dt / 2);
}

PlanPath::PlanPath(const PlanMessage& plan)
    : start_velocity_(plan.start_velocity), t0_(plan.t0), end_(plan_end_time(plan)), dt_(plan.dt) {
  points_.reserve(plan.waypoints.size() + 2);
  points_.push_back(plan.waypoints.front() - plan.start_velocity * plan.dt);
  points_.insert(points_.end(), plan.waypoints.begin(), plan.waypoints.end());
  points_.push_back(plan.waypoints.back());
}

PlanPath::Where PlanPath::locate(TimeNs t) const {
  const double pieces = static_cast<double>(points_.size() - 2);
  const double along = seconds(t - t0_) / dt_ + 0.5;  // 0 where the curve begins
  if (along < 0) return {0, 0, false, -along * dt_};
  if (along >= pieces) return {points_.size() - 3, 1, false};
  const double piece = std::floor(along);
  return {static_cast<std::size_t>(piece), along - piece, true};
}

Eigen::Vector3d PlanPath::position_at(TimeNs t) const {
  const Where at = locate(t);
  const world::ReferencePiece piece{points_[at.piece], points_[at.piece + 1],
                                    points_[at.piece + 2]};
  return piece.position(at.u) - start_velocity_ * at.early;
}

Eigen::Vector3d PlanPath::velocity_at(TimeNs t) const {
  const Where at = locate(t);
  if (!at.inside) return at.early > 0 ? start_velocity_ : Eigen::Vector3d::Zero();
  const world::ReferencePiece piece{points_[at.piece], points_[at.piece + 1],
                                    points_[at.piece + 2]};
  return piece.velocity(at.u) / dt_;
}

Eigen::Vector3d PlanPath::acceleration_at(TimeNs t) const {
  const Where at = locate(t);
  if (!at.inside) return Eigen::Vector3d::Zero();
  const world::ReferencePiece piece{points_[at.piece], points_[at.piece + 1],
                                    points_[at.piece + 2]};
  return piece.second_difference() / (dt_ * dt_);
}

}  // namespace lf::fleet
