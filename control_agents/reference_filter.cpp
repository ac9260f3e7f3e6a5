#include "control_agents/reference_filter.hpp"

#include <cmath>

namespace lf::control {

ReferenceFilter::ReferenceFilter(double bandwidth) : w_(bandwidth) {
  y_.fill(Eigen::Vector3d::Zero());
}

void ReferenceFilter::reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                            const Eigen::Vector3d& acceleration) {
  // Inverts position(), velocity(), acceleration() and jerk() = 0.
  y_[3] = position;
  y_[2] = position + velocity / w_;
  y_[1] = acceleration / (w_ * w_) + 2 * y_[2] - y_[3];
  y_[0] = 3 * y_[1] - 3 * y_[2] + y_[3];
}

void ReferenceFilter::advance(double dt, const Eigen::Vector3d& target_start,
                              const Eigen::Vector3d& target_end) {
  if (!(dt > 0)) return;
  // For a target r + s t, lag i (1-based) settles on r + s t - i s / w. The deviations z_i from
  // that obey z_1' = -w z_1, z_i' = w (z_{i-1} - z_i), so z_i(dt) =
  // exp(-w dt) sum_{j <= i} (w dt)^(i-j) / (i-j)! z_j(0).
  const Eigen::Vector3d slope_lag = (target_end - target_start) / (dt * w_);
  std::array<Eigen::Vector3d, kStages> z;
  for (int i = 0; i < kStages; ++i) z[i] = y_[i] - (target_start - (i + 1) * slope_lag);
  const double decay = std::exp(-w_ * dt), wt = w_ * dt;
  for (int i = 0; i < kStages; ++i) {
    Eigen::Vector3d deviation = Eigen::Vector3d::Zero();
    double coefficient = 1;  // (w dt)^(i-j) / (i-j)!, from j = i down
    for (int j = i; j >= 0; --j) {
      deviation += coefficient * z[j];
      coefficient *= wt / (i - j + 1);
    }
    y_[i] = target_end - (i + 1) * slope_lag + decay * deviation;
  }
}

}  // namespace lf::control
