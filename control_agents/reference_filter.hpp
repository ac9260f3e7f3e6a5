// Smooth reference from a moving target: p(s)/r(s) = (w / (s + w))^4, four cascaded lags.
// Maths: critically damped fourth-order filter, solved exactly for a target moving linearly.
#pragma once

#include <Eigen/Core>
#include <array>

namespace lf::control {

// Position, velocity, acceleration and jerk are all functions of the filter's state, so they
// stay continuous whatever the target does: a jump of the target (a plan switch) only makes the
// snap jump. A target moving at constant velocity is followed with lag 4 / w.
class ReferenceFilter {
 public:
  static constexpr int kStages = 4;

  explicit ReferenceFilter(double bandwidth);

  void reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
             const Eigen::Vector3d& acceleration);
  // Advances by dt while the target moves linearly from target_start to target_end.
  void advance(double dt, const Eigen::Vector3d& target_start, const Eigen::Vector3d& target_end);

  Eigen::Vector3d position() const { return y_[3]; }
  Eigen::Vector3d velocity() const { return w_ * (y_[2] - y_[3]); }
  Eigen::Vector3d acceleration() const { return w_ * w_ * (y_[1] - 2 * y_[2] + y_[3]); }
  Eigen::Vector3d jerk() const { return w_ * w_ * w_ * (y_[0] - 3 * y_[1] + 3 * y_[2] - y_[3]); }
  // Time lag behind a target moving at constant velocity.
  double ramp_lag() const { return kStages / w_; }

 private:
  double w_;
  std::array<Eigen::Vector3d, kStages> y_;  // outputs of the lags; the last is the position
};

}  // namespace lf::control
