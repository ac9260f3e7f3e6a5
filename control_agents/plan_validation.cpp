#include "control_agents/plan_validation.hpp"

#include <cmath>

#include "fleet_api/state_plausibility.hpp"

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

// Index of the first waypoint beyond the box no fleet leaves, or -1.
long first_far_waypoint(const fleet::PlanMessage& plan) {
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k)
    if (plan.waypoints[k].cwiseAbs().maxCoeff() > fleet::kMaxCoordinate)
      return static_cast<long>(k);
  return -1;
}

// Index of the first step (waypoint k to k + 1) faster than max_speed, or -1.
long first_fast_step(const fleet::PlanMessage& plan, double max_speed) {
  for (std::size_t k = 0; k + 1 < plan.waypoints.size(); ++k)
    if ((plan.waypoints[k + 1] - plan.waypoints[k]).norm() > max_speed * plan.dt)
      return static_cast<long>(k);
  return -1;
}

// Why the plan's size, speed or time cannot be a plan of this fleet's, or empty. Run after the
// finiteness checks; bounding t0 and dt keeps every time sum on the plan within an int64.
std::string implausible_plan(const fleet::PlanMessage& plan, std::optional<fleet::TimeNs> now,
                             const PlanLimits& limits) {
  if (plan.dt < limits.min_step_s || plan.dt > limits.max_step_s)
    return plan_name(plan)
        .append(" has a step dt of ")
        .append(std::to_string(plan.dt))
        .append(" s");
  if (const long k = first_far_waypoint(plan); k >= 0)
    return plan_name(plan).append(" has a waypoint 100 km out (index ").append(std::to_string(k)) +
           ")";
  if (const long k = first_fast_step(plan, limits.max_speed_mps); k >= 0)
    return plan_name(plan).append(" moves faster than any robot from waypoint ") +
           std::to_string(k);
  if (plan.start_velocity.norm() > limits.max_speed_mps)
    return plan_name(plan).append(" has a start_velocity faster than any robot");
  constexpr fleet::TimeNs kMaxStamp = fleet::TimeNs{1} << 62;  // 146 years from the epoch
  if (plan.t0 > kMaxStamp || plan.t0 < -kMaxStamp)
    return plan_name(plan).append(" has a t0 on no fleet clock");
  if (now && fleet::seconds(plan.t0 - *now) > limits.max_lead_s)
    return plan_name(plan).append(" starts ") + std::to_string(fleet::seconds(plan.t0 - *now)) +
           " s after the agent's clock";
  return {};
}

}  // namespace

std::string plan_rejection(const fleet::PlanMessage& plan, const std::string& robot,
                           std::optional<std::uint64_t> current_plan_id,
                           std::optional<fleet::TimeNs> now, const PlanLimits& limits) {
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
  if (std::string why = implausible_plan(plan, now, limits); !why.empty()) return why;
  if (current_plan_id && plan.plan_id < *current_plan_id)
    return plan_name(plan)
        .append(" is older than the current plan ")
        .append(std::to_string(*current_plan_id));
  if (current_plan_id && plan.plan_id == *current_plan_id)
    return plan_name(plan).append(" is already the current plan");
  return {};
}

}  // namespace lf::control
