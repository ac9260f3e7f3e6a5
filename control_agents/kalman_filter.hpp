// Kalman filter of one axis (x, y, z or unwrapped yaw) on position measurements only.
// Maths: constant-acceleration model driven by white jerk, exact discretisation for any step.
#pragma once

#include <Eigen/Core>

namespace lf::control {

struct AxisNoise {
  double jerk_density = 5;              // white-jerk power spectral density, units^2 / s^5
  double measurement_std = 0.001;       // position measurement standard deviation, units
  double initial_velocity_std = 1;      // units/s, at (re)initialisation
  double initial_acceleration_std = 3;  // units/s^2, at (re)initialisation
};

// State [position, velocity, acceleration] of one axis.
class AxisKalmanFilter {
 public:
  using State = Eigen::Vector3d;
  using Covariance = Eigen::Matrix3d;

  explicit AxisKalmanFilter(const AxisNoise& noise = {});

  // Restarts at a measured position, at rest, with the initial uncertainties of AxisNoise.
  void reset(double position);
  void predict(double dt);
  // Position update; extra_variance widens the measurement noise (e.g. for a late measurement).
  void update(double measured_position, double extra_variance = 0);
  // The state dt ahead, the filter itself unchanged.
  State predicted(double dt) const;

  const State& state() const { return state_; }
  const Covariance& covariance() const { return covariance_; }
  // Variance added to the position over dt by the process noise alone.
  double position_process_variance(double dt) const { return process_noise(dt)(0, 0); }
  // Shifts the state by a constant (used to keep an unwrapped angle bounded).
  void shift_position(double offset) { state_(0) += offset; }

 private:
  static Eigen::Matrix3d transition(double dt);
  Eigen::Matrix3d process_noise(double dt) const;

  AxisNoise noise_;
  State state_ = State::Zero();
  Covariance covariance_ = Covariance::Identity();
};

}  // namespace lf::control
