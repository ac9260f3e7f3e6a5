#include "control_agents/reference_trajectory.hpp"

#include <algorithm>

namespace lf::control {

ReferenceTrajectory::ReferenceTrajectory(const ReferenceOptions& options)
    : options_(options),
      filter_(options.bandwidth),
      lead_(options.lead_by_filter_lag ? fleet::nanoseconds(filter_.ramp_lag()) : 0) {}

void ReferenceTrajectory::start(fleet::TimeNs t, const Eigen::Vector3d& position) {
  hold_point_ = position;
  restart(t, ReferenceState{position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
}

void ReferenceTrajectory::restart(fleet::TimeNs t, const ReferenceState& state) {
  filter_.reset(state.position, state.velocity, state.acceleration);
  state_ = state;
  time_ = t;
  blend_offset_.setZero();
}

void ReferenceTrajectory::follow(const fleet::PlanMessage& plan) {
  const Eigen::Vector3d old_target = time_ ? target_at(*time_) : Eigen::Vector3d::Zero();
  path_ = PlanPath(plan);
  following_plan_ = true;
  if (time_) begin_blend_from(old_target);
}

void ReferenceTrajectory::hold(const Eigen::Vector3d& point) {
  const Eigen::Vector3d old_target = time_ ? target_at(*time_) : Eigen::Vector3d::Zero();
  hold_point_ = point;
  following_plan_ = false;
  if (time_) begin_blend_from(old_target);
}

void ReferenceTrajectory::begin_blend_from(const Eigen::Vector3d& old_target) {
  blend_start_ = *time_;
  blend_offset_ = old_target - unblended_target_at(*time_);
}

Eigen::Vector3d ReferenceTrajectory::unblended_target_at(fleet::TimeNs t) const {
  return following_plan_ ? path_.position_at(t + lead_) : hold_point_;
}

Eigen::Vector3d ReferenceTrajectory::target_at(fleet::TimeNs t) const {
  const double blend_left = options_.switch_blend_time > 0
                                ? 1 - fleet::seconds(t - blend_start_) / options_.switch_blend_time
                                : 0;
  const Eigen::Vector3d target = unblended_target_at(t);
  return blend_left > 0 ? Eigen::Vector3d(target + blend_left * blend_offset_) : target;
}

void ReferenceTrajectory::advance_filter(fleet::TimeNs from, fleet::TimeNs to) {
  // At most kMaxSubsteps, so that a long pause between steps costs a bounded time.
  constexpr fleet::TimeNs kMaxSubsteps = 256;
  const fleet::TimeNs max_substep = std::max<fleet::TimeNs>(
      {1, fleet::nanoseconds(options_.max_substep), (to - from) / kMaxSubsteps + 1});
  while (from < to) {
    const fleet::TimeNs next = std::min(to, from + max_substep);
    filter_.advance(fleet::seconds(next - from), target_at(from), target_at(next));
    from = next;
  }
}

const ReferenceState& ReferenceTrajectory::advance(fleet::TimeNs now) {
  if (!time_ || now <= *time_) return state_;
  advance_filter(*time_, now);
  time_ = now;
  state_ = {filter_.position(), filter_.velocity(), filter_.acceleration()};
  return state_;
}

}  // namespace lf::control
