// A holonomic ground robot (e.g. Robomaster) on the plane of its start height: its velocity
// follows the command as a first-order lag, dv/dt = (v_cmd - v) / tau, with |dv/dt| <= a_max.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fleet_api/robot_messages.hpp"

namespace lf::sim {

struct GroundRobotParams {
  double velocity_time_constant = 0.1;  // s
  double max_acceleration = 2.0;        // m/s^2, norm of the planar acceleration
  double max_speed = 3.5;               // m/s, commands beyond it are scaled down
  double yaw_time_constant = 0.1;       // s, the yaw rate's lag
  double max_yaw_rate = 3.0;            // rad/s
};

struct GroundRobotState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // z stays at the start height
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  // of the last step
  double yaw = 0;
  double yaw_rate = 0;
};

class GroundRobotModel {
 public:
  GroundRobotModel(const GroundRobotParams& params, const Eigen::Vector3d& start, double start_yaw);

  void step(double dt, const fleet::VelocityCommand& command);

  const GroundRobotState& state() const { return state_; }
  Eigen::Quaterniond orientation() const;

 private:
  Eigen::Vector2d limited_velocity(const Eigen::Vector2d& commanded) const;
  void respond_yaw(double dt, double commanded_rate);

  GroundRobotParams params_;
  GroundRobotState state_;
};

}  // namespace lf::sim
