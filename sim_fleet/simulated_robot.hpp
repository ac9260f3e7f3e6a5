// One simulated robot: its dynamics model and the command it holds. Commands are a zero-order
// hold: the latest one acts until replaced (ground robots stop after a timeout without one).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <variant>

#include "fleet_api/robot_messages.hpp"
#include "sim_fleet/fleet_config.hpp"
#include "sim_fleet/ground_robot_model.hpp"
#include "sim_fleet/multirotor_model.hpp"

namespace lf::sim {

// What the robot really does, for tests, monitors and plots (agents see only the poses).
struct TrueState {
  std::string id;
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  fleet::TimeNs stamp = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double roll = 0;
  double pitch = 0;
  double yaw = 0;
  double thrust = 0;                          // N (multirotors)
  double true_mass = 0;                       // kg (multirotors)
  bool landed = false;                        // multirotors resting on the floor
  std::optional<fleet::TimeNs> last_command;  // when the latest command arrived (fleet clock)
};

class SimulatedRobot {
 public:
  // A multirotor starting above its floor holds nominal hover thrust, level, until its first
  // command (as if its own controller had it hovering); one on the floor starts with no thrust.
  SimulatedRobot(const RobotSpec& spec, const FleetConfig& config);

  // False (and ignored) when the command's kind is not the robot's or a value is not finite.
  bool hold(const fleet::Command& command, fleet::TimeNs now);
  // One physics step of dt seconds ending at `now` + dt; wind is the air velocity (m/s).
  void step(double dt, fleet::TimeNs now, const Eigen::Vector3d& wind);

  const RobotSpec& spec() const { return spec_; }
  Eigen::Vector3d position() const;
  Eigen::Vector3d velocity() const;  // a ground robot's with z = 0
  Eigen::Quaterniond orientation() const;
  TrueState true_state(fleet::TimeNs now) const;

 private:
  fleet::VelocityCommand ground_command(fleet::TimeNs now) const;

  RobotSpec spec_;
  fleet::TimeNs ground_command_timeout_;
  std::variant<MultirotorModel, GroundRobotModel> model_;
  fleet::Command command_;
  std::optional<fleet::TimeNs> command_received_;
};

}  // namespace lf::sim
