// Ground-robot (holonomic) command: the regulator's planar acceleration integrated to a velocity.
// Maths: v_k = sat_speed(v_{k-1} + sat_accel(a) dt), kept near the measured velocity (no wind-up).
#pragma once

#include <Eigen/Core>

namespace lf::control {

struct GroundLimits {
  double max_speed = 1.5;          // m/s
  double max_acceleration = 2.0;   // m/s^2, also when braking
  double max_velocity_lead = 0.5;  // m/s: how far the command may run ahead of the measurement
  // s: the wheels follow a velocity command as a first-order lag of this time constant (the
  // simulated robot's), which the acceleration feedforward leads by.
  double velocity_time_constant = 0.1;
};

class VelocityIntegrator {
 public:
  explicit VelocityIntegrator(const GroundLimits& limits);

  void reset(const Eigen::Vector2d& velocity) { command_ = velocity; }
  // Integrates the (limited) acceleration over dt from the last command.
  const Eigen::Vector2d& step(const Eigen::Vector2d& acceleration,
                              const Eigen::Vector2d& measured_velocity, double dt);
  // Slows towards standstill at the acceleration limit.
  const Eigen::Vector2d& brake(double dt);
  const Eigen::Vector2d& command() const { return command_; }

 private:
  GroundLimits limits_;
  Eigen::Vector2d command_ = Eigen::Vector2d::Zero();
};

}  // namespace lf::control
