#include "control_agents/reference_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace lf::control {

ReferenceTrajectory::ReferenceTrajectory(const ReferenceOptions& options) : options_(options) {}

void ReferenceTrajectory::start(fleet::TimeNs t, const Eigen::Vector3d& position) {
  hold_point_ = position;
  time_ = t;
  state_ = ReferenceState{position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  begin_blend();  // a plan that came first is joined from rest here
}

void ReferenceTrajectory::restart(fleet::TimeNs t, const ReferenceState& state) {
  time_ = t;
  state_ = state;
  begin_blend();
}

void ReferenceTrajectory::follow(const fleet::PlanMessage& plan) {
  path_ = fleet::PlanPath(plan);
  following_plan_ = true;
  if (time_) begin_blend();
}

void ReferenceTrajectory::hold(const Eigen::Vector3d& point) {
  hold_point_ = point;
  following_plan_ = false;
  if (time_) begin_blend();
}

ReferenceState ReferenceTrajectory::target_at(fleet::TimeNs t) const {
  if (!following_plan_) return {hold_point_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  return {path_.position_at(t), path_.velocity_at(t), path_.acceleration_at(t)};
}

// The offset e(s) = e0 h00(s) + e1 T h10(s), s = (t - start) / T, with the cubic Hermite bases
// h00 = 2s^3 - 3s^2 + 1 and h10 = s^3 - 2s^2 + s: it starts at (e0, e1) and ends at rest at zero.
// Its acceleration is linear in s, so its largest is at an end; T is the shortest that keeps both
// ends within blend_acceleration.
void ReferenceTrajectory::begin_blend(double duration) {
  const ReferenceState target = target_at(*time_);
  blend_.start = *time_;
  blend_.position_offset = state_.position - target.position;
  blend_.velocity_offset = state_.velocity - target.velocity;
  const Eigen::Vector3d& e0 = blend_.position_offset;
  const Eigen::Vector3d& e1 = blend_.velocity_offset;
  if (e0.norm() < 1e-9 && e1.norm() < 1e-9) {
    blend_.duration = 0;
    return;
  }
  if (duration > 0) {
    blend_.duration = duration;
    return;
  }
  const double a = std::max(options_.blend_acceleration, 1e-6);
  const auto peak = [&](double T) {
    return std::max((-6 * e0 / (T * T) - 4 * e1 / T).norm(),
                    (6 * e0 / (T * T) + 2 * e1 / T).norm());
  };
  // The peak is not monotone in T (a braking blend meets the bound exactly at T = |e1| / a, and
  // exceeds it again for somewhat longer T): the shortest T on a fine geometric scan.
  double shortest = 1e-3;
  while (peak(shortest) > a * (1 + 1e-9) && shortest < 60) shortest *= 1.02;
  blend_.duration = std::max(options_.switch_blend_time, shortest);
}

// Braking at a constant blend_acceleration: the offset from the stop point is -v T / 2 with
// velocity v over T = |v| / a, for which the blend's acceleration is exactly -v / T throughout.
void ReferenceTrajectory::hold_here() {
  const double a = std::max(options_.blend_acceleration, 1e-6);
  const double speed = state_.velocity.norm();
  hold_point_ = state_.position + state_.velocity * speed / (2 * a);
  following_plan_ = false;
  if (time_) begin_blend(speed / a);
}

Eigen::Vector3d ReferenceTrajectory::acceleration_ahead(double lead) const {
  if (!time_ || lead <= 0) return state_.acceleration;
  const fleet::TimeNs now = *time_;
  return state_.acceleration - target_at(now).acceleration +
         target_at(now + fleet::nanoseconds(lead)).acceleration;
}

const ReferenceState& ReferenceTrajectory::advance(fleet::TimeNs now) {
  if (!time_ || now <= *time_) return state_;
  time_ = now;
  state_ = target_at(now);
  const double elapsed = fleet::seconds(now - blend_.start);
  if (blend_.duration > 0 && elapsed < blend_.duration) {
    const double T = blend_.duration;
    const double s = elapsed / T;
    const Eigen::Vector3d& e0 = blend_.position_offset;
    const Eigen::Vector3d& e1 = blend_.velocity_offset;
    state_.position += e0 * (2 * s * s * s - 3 * s * s + 1) + e1 * T * (s * s * s - 2 * s * s + s);
    state_.velocity += e0 * (6 * s * s - 6 * s) / T + e1 * (3 * s * s - 4 * s + 1);
    state_.acceleration += e0 * (12 * s - 6) / (T * T) + e1 * (6 * s - 4) / T;
  }
  return state_;
}

}  // namespace lf::control
