#include "sim_fleet/multirotor_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

#include "sim_fleet/euler_zyx.hpp"

namespace lf::sim {
namespace {

// Scales (roll, pitch) down along their ray until the tilt is max_tilt: the direction of the
// horizontal thrust is kept. Bisection, since tilt(s roll, s pitch) has no simple inverse.
std::pair<double, double> limit_tilt(double roll, double pitch, double max_tilt) {
  if (tilt_angle(roll, pitch) <= max_tilt) return {roll, pitch};
  double inside = 0.0;
  double outside = 1.0;
  for (int i = 0; i < 40; ++i) {
    const double middle = 0.5 * (inside + outside);
    (tilt_angle(middle * roll, middle * pitch) <= max_tilt ? inside : outside) = middle;
  }
  return {inside * roll, inside * pitch};
}

Eigen::Vector3d drag_force(const MultirotorParams& params, const Eigen::Vector3d& air_velocity) {
  return -(params.drag_linear + params.drag_quadratic * air_velocity.norm()) * air_velocity;
}

}  // namespace

MultirotorModel::MultirotorModel(const MultirotorParams& params, double nominal_mass,
                                 double true_mass, const Eigen::Vector3d& start, double start_yaw)
    : params_(params),
      true_mass_(true_mass),
      max_thrust_(params.max_thrust_to_weight * nominal_mass * fleet::kGravity) {
  state_.position = start;
  state_.position.z() = std::max(start.z(), params.floor_height);
  state_.yaw = start_yaw;
  state_.landed = state_.position.z() <= params.floor_height;
}

fleet::AttitudeCommand MultirotorModel::limited(const fleet::AttitudeCommand& command) const {
  fleet::AttitudeCommand result = command;
  // One angle alone is the tilt, so each is clamped to the limit (and below 90 degrees, where
  // the tilt would fold back) before the pair is scaled along its ray.
  const double single_axis = std::min(params_.max_tilt, 1.5);
  std::tie(result.roll, result.pitch) =
      limit_tilt(std::clamp(command.roll, -single_axis, single_axis),
                 std::clamp(command.pitch, -single_axis, single_axis), params_.max_tilt);
  result.yaw_rate = std::clamp(command.yaw_rate, -params_.max_yaw_rate, params_.max_yaw_rate);
  result.thrust = std::clamp(command.thrust, 0.0, max_thrust_);
  return result;
}

Eigen::Quaterniond MultirotorModel::orientation() const {
  return orientation_zyx(state_.roll, state_.pitch, state_.yaw);
}

void MultirotorModel::step(double dt, const fleet::AttitudeCommand& command,
                           const Eigen::Vector3d& wind) {
  const fleet::AttitudeCommand target = limited(command);
  respond_attitude(dt, target);
  state_.thrust = target.thrust;
  const Eigen::Vector3d total_force = force(wind);
  // Resting on the floor while the forces push down: the floor and friction hold it still.
  state_.landed = state_.position.z() <= params_.floor_height && total_force.z() <= 0.0;
  if (state_.landed) {
    state_.velocity.setZero();
    state_.acceleration.setZero();
    return;
  }
  // Semi-implicit Euler: the new velocity moves the position, stable and first-order accurate.
  state_.acceleration = total_force / true_mass_;
  state_.velocity += state_.acceleration * dt;
  state_.position += state_.velocity * dt;
  stay_above_floor(total_force);
}

void MultirotorModel::respond_attitude(double dt, const fleet::AttitudeCommand& target) {
  // The exact discrete form of the first-order lag, so it reaches 63 % at the time constant for
  // any step length.
  const double blend = 1.0 - std::exp(-dt / params_.attitude_time_constant);
  state_.roll += (target.roll - state_.roll) * blend;
  state_.pitch += (target.pitch - state_.pitch) * blend;
  state_.yaw = std::remainder(state_.yaw + target.yaw_rate * dt, 2.0 * std::numbers::pi);
}

Eigen::Vector3d MultirotorModel::force(const Eigen::Vector3d& wind) const {
  const Eigen::Vector3d body_z = orientation() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d weight(0.0, 0.0, -true_mass_ * fleet::kGravity);
  return state_.thrust * body_z + weight + drag_force(params_, state_.velocity - wind);
}

void MultirotorModel::stay_above_floor(const Eigen::Vector3d& total_force) {
  if (state_.position.z() > params_.floor_height) return;
  // An inelastic touchdown: it stops on the floor unless the thrust is already lifting it.
  state_.position.z() = params_.floor_height;
  state_.velocity.z() = std::max(state_.velocity.z(), 0.0);
  state_.landed = total_force.z() <= 0.0;
  if (state_.landed) {
    state_.velocity.setZero();
    state_.acceleration.setZero();
  }
}

}  // namespace lf::sim
