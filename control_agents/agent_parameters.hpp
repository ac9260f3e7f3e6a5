// Everything that configures one control agent: robot kind and mass, loop rate, LQR weights,
// limits, and the options of each component. Maths: none; defaults follow the LF paper.
#pragma once

#include <string>

#include "control_agents/disturbance_observer.hpp"
#include "control_agents/error_model.hpp"
#include "control_agents/failsafe.hpp"
#include "control_agents/flatness_map.hpp"
#include "control_agents/lqr_regulator.hpp"
#include "control_agents/reference_trajectory.hpp"
#include "control_agents/safety_filter.hpp"
#include "control_agents/state_estimator.hpp"
#include "control_agents/velocity_integrator.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct AgentParameters {
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  double mass = 1.0;  // kg, multirotor
  // N/(m/s), multirotor: the airframe's linear drag, -drag_linear v, flown against in the
  // feedforward (0: none; the disturbance observer learns whatever the model leaves).
  double drag_linear = 0;
  double loop_rate_hz = 100;  // the gain is designed for this step; 50-100 Hz is typical
  StateWeights q = default_state_weights();
  InputWeights r = default_input_weights();
  double feedforward_gain = 1.0;  // k_ff on the reference acceleration
  double reference_yaw = 0;       // rad; the paper sets yaw to 0
  double max_acceleration = 6.0;  // m/s^2, norm of the regulator's acceleration
  double max_yaw_rate = 1.5;      // rad/s
  FlatnessLimits flatness{};      // multirotor
  // s, the time constant of a multirotor's roll and pitch after a command (its attitude loop),
  // for dead reckoning while blind: the nominal value, which safety.response_lag bounds above.
  double attitude_time_constant = 0.07;
  GroundLimits ground{};  // ground robot
  EstimatorOptions estimator{};
  // Carry each pose over its latency, from its stamp to the step, on the accelerations the
  // commands gave (latency_predictor.hpp); off, on the Kalman filter's own acceleration.
  bool compensate_latency = true;
  DisturbanceOptions disturbance{};  // multirotor only
  ReferenceOptions reference{};
  FailsafeOptions failsafe{};
  double radius = 0.2;  // m, the robot's bounding sphere (its footprint for a ground robot)
  // The safety filter's options; the kind's defaults are multirotor_safety_options() and
  // ground_safety_options().
  SafetyOptions safety = multirotor_safety_options();
};

// The first invalid parameter and why, or empty. (Q and R are checked by the LQR design.)
std::string parameter_problem(const AgentParameters& parameters);

}  // namespace lf::control
