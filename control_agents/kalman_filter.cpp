#include "control_agents/kalman_filter.hpp"

namespace lf::control {

AxisKalmanFilter::AxisKalmanFilter(const AxisNoise& noise) : noise_(noise) {
  reset(0);
}

void AxisKalmanFilter::reset(double position) {
  state_ << position, 0, 0;
  const double r = noise_.measurement_std * noise_.measurement_std;
  covariance_ = Eigen::Vector3d(r, noise_.initial_velocity_std * noise_.initial_velocity_std,
                                noise_.initial_acceleration_std * noise_.initial_acceleration_std)
                    .asDiagonal();
}

Eigen::Matrix3d AxisKalmanFilter::transition(double dt) {
  Eigen::Matrix3d f;
  f << 1, dt, 0.5 * dt * dt, 0, 1, dt, 0, 0, 1;
  return f;
}

// Integral over the step of F(s) G q G^T F(s)^T with G = [0, 0, 1]^T (white jerk).
Eigen::Matrix3d AxisKalmanFilter::process_noise(double dt) const {
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt, dt5 = dt4 * dt;
  Eigen::Matrix3d q;
  q << dt5 / 20, dt4 / 8, dt3 / 6, dt4 / 8, dt3 / 3, dt2 / 2, dt3 / 6, dt2 / 2, dt;
  return noise_.jerk_density * q;
}

void AxisKalmanFilter::predict(double dt) {
  if (dt <= 0) return;
  const Eigen::Matrix3d f = transition(dt);
  state_ = f * state_;
  covariance_ = f * covariance_ * f.transpose() + process_noise(dt);
}

AxisKalmanFilter::State AxisKalmanFilter::predicted(double dt) const {
  return dt <= 0 ? state_ : State(transition(dt) * state_);
}

void AxisKalmanFilter::update(double measured_position, double extra_variance) {
  const double r = noise_.measurement_std * noise_.measurement_std + extra_variance;
  const double innovation_variance = covariance_(0, 0) + r;
  const Eigen::Vector3d gain = covariance_.col(0) / innovation_variance;
  state_ += gain * (measured_position - state_(0));
  // Joseph form: stays symmetric positive definite despite rounding.
  Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity();
  i_kh.col(0) -= gain;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + gain * r * gain.transpose();
}

}  // namespace lf::control
