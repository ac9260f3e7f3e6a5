// State estimate of one robot from motion-capture poses: position, velocity, acceleration, yaw.
// Maths: one AxisKalmanFilter per axis and one on the unwrapped yaw (LF paper, section Freyja).
#pragma once

#include <array>
#include <optional>

#include "control_agents/kalman_filter.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct EstimatorOptions {
  AxisNoise position{};                                         // metres
  AxisNoise yaw{.jerk_density = 10, .measurement_std = 0.005};  // radians
  // A measurement older than the newest one by more than this is dropped (seconds).
  double max_measurement_lag = 0.1;
  // After a gap this long between measurements the filters restart at the new one (seconds).
  double restart_gap = 0.5;
  // Estimates are extrapolated at most this far past the newest measurement (seconds).
  double max_extrapolation = 0.5;
};

struct EstimatedState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double yaw = 0;       // rad, in [-pi, pi)
  double yaw_rate = 0;  // rad/s
};

// What became of a measurement.
enum class PoseUse { initialised, applied, applied_late, dropped_too_late };

// The filters hold the posterior at the newest measurement time; estimates at a later time are
// predictions from there, so a measurement that arrives late but in order is used exactly. One
// older than the newest (out of order) is applied at the newest time without going back: shifted
// forward along the estimated motion, with its noise widened by the prediction variance.
class PoseEstimator {
 public:
  explicit PoseEstimator(const EstimatorOptions& options = {});

  PoseUse add_pose(fleet::TimeNs stamp, const Eigen::Vector3d& position, double yaw);
  bool initialised() const { return filter_time_.has_value(); }
  // Stamp of the newest measurement applied; empty before the first.
  std::optional<fleet::TimeNs> newest_stamp() const { return filter_time_; }
  // The estimate at t (never before the newest measurement); zero before the first measurement.
  EstimatedState estimate_at(fleet::TimeNs t) const;

 private:
  void restart(fleet::TimeNs stamp, const Eigen::Vector3d& position, double yaw);
  void apply_in_order(double dt, const Eigen::Vector3d& position, double yaw);
  void apply_late(double lag, const Eigen::Vector3d& position, double yaw);
  void keep_yaw_bounded();

  EstimatorOptions options_;
  std::array<AxisKalmanFilter, 3> axes_;
  AxisKalmanFilter yaw_;  // unwrapped: measurements are taken to the branch nearest the estimate
  std::optional<fleet::TimeNs> filter_time_;
};

}  // namespace lf::control
