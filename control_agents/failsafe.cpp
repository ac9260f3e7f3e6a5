#include "control_agents/failsafe.hpp"

#include <cmath>

namespace lf::control {

bool pose_is_stale(std::optional<fleet::TimeNs> newest_pose, fleet::TimeNs now,
                   const FailsafeOptions& options) {
  return !newest_pose || fleet::seconds(now - *newest_pose) > options.pose_timeout;
}

bool plan_is_stale(fleet::TimeNs plan_end, fleet::TimeNs now, const FailsafeOptions& options) {
  return fleet::seconds(now - plan_end) > options.stale_plan_age;
}

fleet::AgentStatus select_status(const StatusInputs& inputs) {
  if (!inputs.pose_fresh || inputs.server_silent) return fleet::AgentStatus::failsafe;
  if (!inputs.has_plan) return fleet::AgentStatus::idle;
  if (inputs.plan_stale || inputs.plan_finished) return fleet::AgentStatus::holding;
  return fleet::AgentStatus::tracking;
}

DescentProfile::DescentProfile(const FailsafeOptions& options) : options_(options) {}

void DescentProfile::begin(fleet::TimeNs t, double vertical_velocity) {
  start_ = t;
  const double change = -options_.descent_speed - vertical_velocity;
  ramp_sign_ = change < 0 ? -1 : 1;
  ramp_duration_ = std::abs(change) / options_.descent_acceleration;
}

double DescentProfile::vertical_acceleration(fleet::TimeNs t) const {
  const double elapsed = fleet::seconds(t - start_);
  return elapsed < ramp_duration_ ? ramp_sign_ * options_.descent_acceleration : 0.0;
}

}  // namespace lf::control
