// Angle helpers shared by the estimator and the regulator: wrapping and yaw from a quaternion.
// Maths: yaw of the ZYX Euler angles of robot_messages.hpp, the heading of the rotated x axis.
#pragma once

#include <Eigen/Geometry>

namespace lf::control {

// The same angle in [-pi, pi).
double wrap_angle(double angle);

// Yaw of the ZYX Euler angles; the quaternion need not be normalised.
double yaw_from_quaternion(const Eigen::Quaterniond& orientation);

}  // namespace lf::control
