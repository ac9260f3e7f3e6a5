// The continuous reference p(t), v(t), a(t) a robot tracks, from its discrete plan or a hold point.
// Maths: the piecewise-linear plan path, sampled ahead by the lag of a ReferenceFilter, filtered.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "control_agents/plan_path.hpp"
#include "control_agents/reference_filter.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct ReferenceOptions {
  double bandwidth = 10;           // rad/s of the reference filter: higher, sharper corners
  bool lead_by_filter_lag = true;  // sample the plan 4/bandwidth ahead, so the reference is on time
  double max_substep = 0.02;       // s: longer advances are split, to follow the path's corners
  double switch_blend_time = 0.5;  // s over which the target slides from an old plan to a new one
};

struct ReferenceState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

// Switching the target (a new plan, a hold point) leaves the filter's state alone, so position,
// velocity, acceleration and jerk stay continuous across the switch. The target itself slides
// from the old one to the new one over switch_blend_time, so that a switch is no harsher than a
// corner of a plan (the filter would otherwise see a step of the look-ahead point).
class ReferenceTrajectory {
 public:
  explicit ReferenceTrajectory(const ReferenceOptions& options = {});

  // Starts at rest at `position`, holding it unless a plan is being followed.
  void start(fleet::TimeNs t, const Eigen::Vector3d& position);
  // Starts again from a given state at t, keeping the target (e.g. from the estimate after a
  // failsafe, so the robot is not yanked back to where the reference went meanwhile).
  void restart(fleet::TimeNs t, const ReferenceState& state);
  bool started() const { return time_.has_value(); }

  void follow(const fleet::PlanMessage& plan);  // plan must be valid (plan_validation.hpp)
  void hold(const Eigen::Vector3d& point);
  // Holds wherever the reference is now.
  void hold_here() { hold(state_.position); }
  bool following_plan() const { return following_plan_; }

  // Advances to now (not backwards) and returns the reference there.
  const ReferenceState& advance(fleet::TimeNs now);
  const ReferenceState& current() const { return state_; }

 private:
  Eigen::Vector3d target_at(fleet::TimeNs t) const;
  Eigen::Vector3d unblended_target_at(fleet::TimeNs t) const;
  // After changing the target: slide from old_target, the target just before, to the new one.
  void begin_blend_from(const Eigen::Vector3d& old_target);
  void advance_filter(fleet::TimeNs from, fleet::TimeNs to);

  ReferenceOptions options_;
  ReferenceFilter filter_;
  fleet::TimeNs lead_ = 0;
  PlanPath path_;
  bool following_plan_ = false;
  Eigen::Vector3d hold_point_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d blend_offset_ = Eigen::Vector3d::Zero();  // old target - new, at blend start
  fleet::TimeNs blend_start_ = 0;
  std::optional<fleet::TimeNs> time_;
  ReferenceState state_;
};

}  // namespace lf::control
