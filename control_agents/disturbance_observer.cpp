#include "control_agents/disturbance_observer.hpp"

#include <algorithm>

namespace lf::control {

DisturbanceObserver::DisturbanceObserver(const DisturbanceOptions& options) : options_(options) {}

void DisturbanceObserver::start(fleet::TimeNs t, const Eigen::Vector3d& velocity) {
  start_ = t;
  velocity_ = velocity;
  estimate_.setZero();
}

void DisturbanceObserver::update(const Eigen::Vector3d& measured_velocity,
                                 const Eigen::Vector3d& model_acceleration, double dt) {
  if (!options_.enabled || !start_ || !(dt > 0)) return;
  // Characteristic polynomial s^2 + 2 w s + w^2 of the error (v, d), explicit Euler in dt.
  const double w = options_.bandwidth;
  const Eigen::Vector3d predicted = velocity_ + (model_acceleration + estimate_) * dt;
  const Eigen::Vector3d innovation = measured_velocity - predicted;
  velocity_ = predicted + std::min(1.0, 2 * w * dt) * innovation;
  estimate_ += w * w * dt * innovation;
  // Clip the state itself, so that it cannot wind up while saturated.
  const double norm = estimate_.norm();
  if (norm > options_.max_magnitude) estimate_ *= options_.max_magnitude / norm;
}

Eigen::Vector3d DisturbanceObserver::bias(fleet::TimeNs t) const {
  if (!options_.enabled || !start_) return Eigen::Vector3d::Zero();
  const double since_start = fleet::seconds(t - *start_);
  const double ramp =
      options_.ramp_time > 0 ? std::clamp(since_start / options_.ramp_time, 0.0, 1.0) : 1.0;
  return ramp * estimate_;
}

}  // namespace lf::control
