#include "control_agents/agent_parameters.hpp"

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <utility>

namespace lf::control {
namespace {

bool positive(double value) {
  return std::isfinite(value) && value > 0;
}
bool non_negative(double value) {
  return std::isfinite(value) && value >= 0;
}

using Check = std::pair<bool, const char*>;  // (valid, what it requires)

std::string first_failure(std::initializer_list<Check> checks) {
  for (const Check& check : checks)
    if (!check.first) return check.second;
  return {};
}

std::string estimator_problem(const EstimatorOptions& e) {
  return first_failure({
      {positive(e.position.jerk_density) && positive(e.position.measurement_std) &&
           positive(e.position.initial_velocity_std) &&
           positive(e.position.initial_acceleration_std),
       "estimator.position noise must be positive"},
      {positive(e.yaw.jerk_density) && positive(e.yaw.measurement_std) &&
           positive(e.yaw.initial_velocity_std) && positive(e.yaw.initial_acceleration_std),
       "estimator.yaw noise must be positive"},
      {non_negative(e.max_measurement_lag), "estimator.max_measurement_lag must be >= 0"},
      {positive(e.restart_gap), "estimator.restart_gap must be positive"},
      {non_negative(e.max_extrapolation), "estimator.max_extrapolation must be >= 0"},
  });
}

}  // namespace

std::string parameter_problem(const AgentParameters& p) {
  const FlatnessLimits& f = p.flatness;
  const GroundLimits& g = p.ground;
  const DisturbanceOptions& d = p.disturbance;
  const FailsafeOptions& s = p.failsafe;
  std::string problem = first_failure({
      {p.kind == fleet::RobotKind::multirotor || p.kind == fleet::RobotKind::ground,
       "kind must be multirotor or ground"},
      {positive(p.mass), "mass must be positive"},
      {non_negative(p.drag_linear), "drag_linear must be >= 0"},
      {positive(p.loop_rate_hz) && p.loop_rate_hz <= 1000, "loop_rate_hz must be in (0, 1000]"},
      {std::isfinite(p.feedforward_gain), "feedforward_gain must be finite"},
      {std::isfinite(p.reference_yaw), "reference_yaw must be finite"},
      {positive(p.max_acceleration), "max_acceleration must be positive"},
      {positive(p.max_yaw_rate), "max_yaw_rate must be positive"},
      {non_negative(p.attitude_time_constant) && p.attitude_time_constant <= 1,
       "attitude_time_constant must be in [0, 1] s"},
      {non_negative(p.ground.velocity_time_constant) && p.ground.velocity_time_constant <= 1,
       "ground.velocity_time_constant must be in [0, 1] s"},
      {positive(f.max_tilt) && f.max_tilt < std::numbers::pi / 2,
       "flatness.max_tilt must be in (0, pi/2)"},
      {std::isfinite(f.max_thrust_to_weight) && f.max_thrust_to_weight > 1,
       "flatness.max_thrust_to_weight must be above 1"},
      {non_negative(f.max_downward_acceleration) && f.max_downward_acceleration < fleet::kGravity,
       "flatness.max_downward_acceleration must be in [0, g)"},
      {positive(g.max_speed) && positive(g.max_acceleration) && non_negative(g.max_velocity_lead),
       "ground limits must be positive"},
      {!d.enabled ||
           (positive(d.bandwidth) && non_negative(d.max_magnitude) && non_negative(d.ramp_time)),
       "disturbance options must be positive"},
      {non_negative(p.reference.switch_blend_time) && positive(p.reference.blend_acceleration),
       "reference.switch_blend_time must not be negative and reference.blend_acceleration must be "
       "positive"},
      {positive(s.blind_after) && non_negative(s.reckoning_drift) &&
           non_negative(s.max_reckoning_uncertainty) && positive(s.pose_timeout) &&
           non_negative(s.descent_speed) && positive(s.descent_acceleration) &&
           non_negative(s.stale_plan_age) && non_negative(s.land_after) &&
           std::isfinite(s.landing_height),
       "failsafe options must be positive"},
  });
  if (problem.empty() && !positive(p.radius)) problem = "radius must be positive";
  if (problem.empty())
    problem = SafetyFilter::problem(p.safety, p.kind == fleet::RobotKind::ground);
  return problem.empty() ? estimator_problem(p.estimator) : problem;
}

}  // namespace lf::control
