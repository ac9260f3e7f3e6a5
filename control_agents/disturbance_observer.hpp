// Disturbance observer: a constant acceleration bias d in dv/dt = a_model + d, per axis.
// Maths: Luenberger observer on the velocity error (poles at -bandwidth, critically damped).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct DisturbanceOptions {
  bool enabled = true;
  double bandwidth = 1.5;      // rad/s, of the observer error dynamics
  double max_magnitude = 3.0;  // m/s^2: the estimate is clipped to this norm
  double ramp_time = 2.0;      // s after start over which the correction fades in linearly
};

class DisturbanceObserver {
 public:
  explicit DisturbanceObserver(const DisturbanceOptions& options);

  void start(fleet::TimeNs t, const Eigen::Vector3d& velocity);
  bool started() const { return start_.has_value(); }
  // Takes the velocity as it is, keeping the estimate (after updates were paused).
  void resynchronise(const Eigen::Vector3d& velocity) { velocity_ = velocity; }
  // One step of dt: model_acceleration is what the last command gave on the nominal model over
  // it, measured_velocity the estimate at its end.
  void update(const Eigen::Vector3d& measured_velocity, const Eigen::Vector3d& model_acceleration,
              double dt);
  // The correction to apply at t: the clipped estimate, ramped in after start.
  Eigen::Vector3d bias(fleet::TimeNs t) const;
  const Eigen::Vector3d& raw_estimate() const { return estimate_; }

 private:
  DisturbanceOptions options_;
  std::optional<fleet::TimeNs> start_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d estimate_ = Eigen::Vector3d::Zero();
};

}  // namespace lf::control
