// Multirotor flatness map: commanded acceleration -> roll, pitch, thrust, and its inverse.
// Maths: f = a + g e_z - bias, T = m|f|, body z = f/|f| in the yaw frame (LF paper, f(u)).
#pragma once

#include <Eigen/Core>

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct FlatnessLimits {
  double max_tilt = 0.6;                   // rad between body z and world z
  double max_thrust_to_weight = 2.0;       // thrust <= this * m g
  double max_downward_acceleration = 5.0;  // m/s^2, below g: f_z >= g - this, never free fall
};

struct FlatnessOutput {
  fleet::AttitudeCommand attitude;
  // The acceleration the command gives on the nominal model: the input minus the bias when
  // no limit applied.
  Eigen::Vector3d model_acceleration = Eigen::Vector3d::Zero();
  bool descent_limited = false;  // f_z raised to its minimum
  bool tilt_limited = false;     // horizontal part shortened to the tilt limit
  bool thrust_limited = false;   // shortened to the thrust limit
};

class FlatnessMap {
 public:
  FlatnessMap(double mass, const FlatnessLimits& limits);

  // bias: estimated acceleration disturbance (subtracted); yaw: the robot's current yaw.
  // Limits keep the vertical part first: descent floor, then tilt, then thrust.
  FlatnessOutput attitude_for(const Eigen::Vector3d& acceleration, const Eigen::Vector3d& bias,
                              double yaw, double yaw_rate) const;

  double mass() const { return mass_; }
  double max_thrust() const { return mass_ * limits_.max_thrust_to_weight * fleet::kGravity; }

 private:
  Eigen::Vector3d limited_specific_force(Eigen::Vector3d f, FlatnessOutput& output) const;

  double mass_;
  FlatnessLimits limits_;
};

// Body z in the world for ZYX Euler angles: R(roll, pitch, yaw) e_z, R = Rz(yaw) Ry(pitch)
// Rx(roll).
Eigen::Vector3d body_z_axis(double roll, double pitch, double yaw);

// The multirotor model: a = (T/m) R(roll, pitch, yaw) e_z - g e_z.
Eigen::Vector3d acceleration_from_attitude(const fleet::AttitudeCommand& attitude, double yaw,
                                           double mass);

}  // namespace lf::control
