#include "control_agents/plan_path.hpp"

#include <algorithm>
#include <cmath>

namespace lf::control {

fleet::TimeNs plan_end_time(const fleet::PlanMessage& plan) {
  const auto steps = static_cast<double>(std::max<std::size_t>(plan.waypoints.size(), 1) - 1);
  return plan.t0 + fleet::nanoseconds(plan.dt * steps);
}

PlanPath::PlanPath(const fleet::PlanMessage& plan)
    : waypoints_(plan.waypoints), t0_(plan.t0), end_(plan_end_time(plan)), dt_(plan.dt) {}

Eigen::Vector3d PlanPath::position_at(fleet::TimeNs t) const {
  const double last = static_cast<double>(waypoints_.size() - 1);
  const double steps = std::clamp(fleet::seconds(t - t0_) / dt_, 0.0, last);
  const double segment = std::min(std::floor(steps), std::max(last - 1, 0.0));
  const auto k = static_cast<std::size_t>(segment);
  if (k + 1 >= waypoints_.size()) return waypoints_[k];
  const double fraction = steps - segment;
  return waypoints_[k] + fraction * (waypoints_[k + 1] - waypoints_[k]);
}

}  // namespace lf::control
