// Orientation from the ZYX Euler angles of robot_messages.hpp: yaw about z, then pitch about the
// new y, then roll about the newest x, so R = Rz(yaw) Ry(pitch) Rx(roll) (body to world).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lf::sim {

inline Eigen::Quaterniond orientation_zyx(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

inline Eigen::Matrix3d rotation_zyx(double roll, double pitch, double yaw) {
  return orientation_zyx(roll, pitch, yaw).toRotationMatrix();
}

// The angle between body z and world z; it depends on roll and pitch only.
inline double tilt_angle(double roll, double pitch) {
  const double cosine = std::cos(roll) * std::cos(pitch);
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

}  // namespace lf::sim
