// Rigid-body translational dynamics of a multirotor: m a = T R e_z - m g e_z + F_drag(v - wind),
// R = Rz(yaw) Ry(pitch) Rx(roll), first-order roll/pitch response, integrated yaw rate, floor.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fleet_api/robot_messages.hpp"

namespace lf::sim {

struct MultirotorParams {
  // Roll and pitch approach their (limited) commands as 1 - exp(-t / tau).
  double attitude_time_constant = 0.07;  // s
  double max_tilt = 0.6;                 // rad, angle of body z from world z
  double max_yaw_rate = 3.0;             // rad/s
  // The motors' limit, relative to the nominal weight, so it does not move with mass mismatch.
  double max_thrust_to_weight = 2.0;
  // Aerodynamic drag on the air-relative velocity u: -(linear + quadratic |u|) u, newtons.
  double drag_linear = 0.01;    // N / (m/s)
  double drag_quadratic = 0.0;  // N / (m/s)^2
  double floor_height = 0.0;    // m: the centre cannot go below it
};

struct MultirotorState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // of the last step
  double roll = 0;
  double pitch = 0;
  double yaw = 0;
  double thrust = 0;    // N, after the limit
  bool landed = false;  // resting on the floor: thrust cannot lift it
};

class MultirotorModel {
 public:
  // nominal_mass is what the controllers believe; the body has true_mass.
  MultirotorModel(const MultirotorParams& params, double nominal_mass, double true_mass,
                  const Eigen::Vector3d& start, double start_yaw);

  // One fixed step of dt seconds with the command held and the air moving at wind (m/s).
  void step(double dt, const fleet::AttitudeCommand& command, const Eigen::Vector3d& wind);

  const MultirotorState& state() const { return state_; }
  Eigen::Quaterniond orientation() const;
  double true_mass() const { return true_mass_; }
  double max_thrust() const { return max_thrust_; }

  // The command after the tilt, yaw-rate and thrust limits.
  fleet::AttitudeCommand limited(const fleet::AttitudeCommand& command) const;

 private:
  void respond_attitude(double dt, const fleet::AttitudeCommand& command);
  Eigen::Vector3d force(const Eigen::Vector3d& wind) const;
  void stay_above_floor(const Eigen::Vector3d& force);

  MultirotorParams params_;
  double true_mass_;
  double max_thrust_;
  MultirotorState state_;
};

}  // namespace lf::sim
