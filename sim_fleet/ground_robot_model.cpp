#include "sim_fleet/ground_robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf::sim {

GroundRobotModel::GroundRobotModel(const GroundRobotParams& params, const Eigen::Vector3d& start,
                                   double start_yaw)
    : params_(params) {
  state_.position = start;
  state_.yaw = start_yaw;
}

Eigen::Vector2d GroundRobotModel::limited_velocity(const Eigen::Vector2d& commanded) const {
  const double speed = commanded.norm();
  return speed > params_.max_speed ? Eigen::Vector2d(commanded * (params_.max_speed / speed))
                                   : commanded;
}

void GroundRobotModel::step(double dt, const fleet::VelocityCommand& command) {
  const Eigen::Vector2d error = limited_velocity(command.velocity) - state_.velocity;
  // The lag's exact discrete velocity change, so the response does not depend on dt; the wheels'
  // traction then caps it at a_max dt.
  Eigen::Vector2d change = error * (1.0 - std::exp(-dt / params_.velocity_time_constant));
  const double max_change = params_.max_acceleration * dt;
  if (change.norm() > max_change) change *= max_change / change.norm();
  state_.acceleration = change / dt;
  state_.velocity += change;
  state_.position.head<2>() += state_.velocity * dt;
  respond_yaw(dt, command.yaw_rate);
}

void GroundRobotModel::respond_yaw(double dt, double commanded_rate) {
  const double target = std::clamp(commanded_rate, -params_.max_yaw_rate, params_.max_yaw_rate);
  state_.yaw_rate += (target - state_.yaw_rate) * (1.0 - std::exp(-dt / params_.yaw_time_constant));
  state_.yaw = std::remainder(state_.yaw + state_.yaw_rate * dt, 2.0 * std::numbers::pi);
}

Eigen::Quaterniond GroundRobotModel::orientation() const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(state_.yaw, Eigen::Vector3d::UnitZ()));
}

}  // namespace lf::sim
