#include "control_agents/state_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control_agents/angles.hpp"

namespace lf::control {
namespace {

// The measured position moved forward by `lag` along the estimated motion, and the variance
// that this shift adds.
struct ShiftedMeasurement {
  double position;
  double extra_variance;
};

ShiftedMeasurement shift_forward(const AxisKalmanFilter& filter, double measured, double lag) {
  const AxisKalmanFilter::State& x = filter.state();
  return {measured + x(1) * lag + 0.5 * x(2) * lag * lag,
          filter.position_process_variance(lag) + filter.covariance()(1, 1) * lag * lag};
}

}  // namespace

PoseEstimator::PoseEstimator(const EstimatorOptions& options)
    : options_(options),
      axes_{AxisKalmanFilter(options.position), AxisKalmanFilter(options.position),
            AxisKalmanFilter(options.position)},
      yaw_(options.yaw) {}

PoseUse PoseEstimator::add_pose(fleet::TimeNs stamp, const Eigen::Vector3d& position, double yaw) {
  if (!filter_time_ || fleet::seconds(stamp - *filter_time_) > options_.restart_gap) {
    restart(stamp, position, yaw);
    return PoseUse::initialised;
  }
  const double dt = fleet::seconds(stamp - *filter_time_);
  if (dt >= 0) {
    apply_in_order(dt, position, yaw);
    filter_time_ = stamp;
    return PoseUse::applied;
  }
  if (-dt > options_.max_measurement_lag) return PoseUse::dropped_too_late;
  apply_late(-dt, position, yaw);
  return PoseUse::applied_late;
}

void PoseEstimator::restart(fleet::TimeNs stamp, const Eigen::Vector3d& position, double yaw) {
  for (int axis = 0; axis < 3; ++axis) axes_[axis].reset(position(axis));
  yaw_.reset(wrap_angle(yaw));
  filter_time_ = stamp;
}

void PoseEstimator::apply_in_order(double dt, const Eigen::Vector3d& position, double yaw) {
  for (int axis = 0; axis < 3; ++axis) {
    axes_[axis].predict(dt);
    axes_[axis].update(position(axis));
  }
  yaw_.predict(dt);
  const double estimate = yaw_.state()(0);
  yaw_.update(estimate + wrap_angle(yaw - estimate));
  keep_yaw_bounded();
}

void PoseEstimator::apply_late(double lag, const Eigen::Vector3d& position, double yaw) {
  for (int axis = 0; axis < 3; ++axis) {
    const ShiftedMeasurement shifted = shift_forward(axes_[axis], position(axis), lag);
    axes_[axis].update(shifted.position, shifted.extra_variance);
  }
  // Unwrap against the estimate at the measurement's time, then shift like a position.
  const double then = yaw_.state()(0) - yaw_.state()(1) * lag;
  const ShiftedMeasurement shifted = shift_forward(yaw_, then + wrap_angle(yaw - then), lag);
  yaw_.update(shifted.position, shifted.extra_variance);
  keep_yaw_bounded();
}

void PoseEstimator::keep_yaw_bounded() {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const double turns = std::round(yaw_.state()(0) / kTwoPi);
  if (turns != 0) yaw_.shift_position(-turns * kTwoPi);
}

EstimatedState PoseEstimator::estimate_at(fleet::TimeNs t) const {
  EstimatedState estimate;
  if (!filter_time_) return estimate;
  const double ahead =
      std::clamp(fleet::seconds(t - *filter_time_), 0.0, options_.max_extrapolation);
  for (int axis = 0; axis < 3; ++axis) {
    const AxisKalmanFilter::State x = axes_[axis].predicted(ahead);
    estimate.position(axis) = x(0);
    estimate.velocity(axis) = x(1);
    estimate.acceleration(axis) = x(2);
  }
  const AxisKalmanFilter::State yaw = yaw_.predicted(ahead);
  estimate.yaw = wrap_angle(yaw(0));
  estimate.yaw_rate = yaw(1);
  return estimate;
}

}  // namespace lf::control
