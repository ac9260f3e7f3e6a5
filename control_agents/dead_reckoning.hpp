// Dead reckoning of one robot while its poses are missing: its state carried forward on the
// accelerations its commands give, through the robot's response lag.
// Maths: a double integrator with the acceleration held between commands; a multirotor's
// acceleration is its commanded thrust along a body axis that follows the commanded roll and
// pitch as a first-order lag (its attitude loop), a = (T/m) R e_z - g e_z + disturbance.
#pragma once

#include <Eigen/Core>

#include "control_agents/state_estimator.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

class DeadReckoning {
 public:
  // Position and velocity of the estimate at t become the state; yaw is held, its rate zero.
  void start(fleet::TimeNs t, const EstimatedState& estimate);
  // The state is carried to t, and from t on the acceleration is `acceleration`.
  void command(fleet::TimeNs t, const Eigen::Vector3d& acceleration);
  // The state at t (taken as the last call's time if earlier).
  EstimatedState at(fleet::TimeNs t) const;
  bool started() const { return started_; }

 private:
  bool started_ = false;
  fleet::TimeNs time_ = 0;
  EstimatedState state_;
};

// The roll and pitch a multirotor has reached, following its commands with time constant tau;
// the thrust acts at once.
class AttitudeResponse {
 public:
  explicit AttitudeResponse(double time_constant) : time_constant_(time_constant) {}
  // The command held for the next dt seconds: the attitude moves towards it, and the result is
  // the acceleration the model gives halfway through (the step's mean, to second order).
  Eigen::Vector3d follow(const fleet::AttitudeCommand& command, double dt, double yaw, double mass);

 private:
  double time_constant_;
  fleet::AttitudeCommand reached_;
};

}  // namespace lf::control
