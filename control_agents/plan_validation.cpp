#include "control_agents/plan_validation.hpp"

#include <cmath>

namespace lf::control {
namespace {

std::string plan_name(const fleet::PlanMessage& plan) {
  return std::string("plan ").append(std::to_string(plan.plan_id));
}

// Index of the first waypoint with a non-finite coordinate, or -1.
long first_non_finite_waypoint(const fleet::PlanMessage& plan) {
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k)
    if (!plan.waypoints[k].allFinite()) return static_cast<long>(k);
  return -1;
}

}  // namespace

std::string plan_rejection(const fleet::PlanMessage& plan, const std::string& robot,
                           std::optional<std::uint64_t> current_plan_id) {
  if (plan.robot != robot)
    return plan_name(plan)
        .append(" is for robot '")
        .append(plan.robot)
        .append("', not '")
        .append(robot)
        .append("'");
  if (plan.waypoints.empty()) return plan_name(plan).append(" has no waypoints");
  if (!std::isfinite(plan.dt) || plan.dt <= 0)
    return plan_name(plan).append(" has a step dt that is not a positive finite number");
  if (const long k = first_non_finite_waypoint(plan); k >= 0)
    return plan_name(plan)
        .append(" has a non-finite waypoint (index ")
        .append(std::to_string(k))
        .append(")");
  if (!plan.start_velocity.allFinite())
    return plan_name(plan).append(" has a start_velocity that is not finite");
  if (current_plan_id && plan.plan_id < *current_plan_id)
    return plan_name(plan)
        .append(" is older than the current plan ")
        .append(std::to_string(*current_plan_id));
  if (current_plan_id && plan.plan_id == *current_plan_id)
    return plan_name(plan).append(" is already the current plan");
  return {};
}

}  // namespace lf::control
