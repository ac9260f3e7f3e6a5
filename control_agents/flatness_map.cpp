#include "control_agents/flatness_map.hpp"

#include <algorithm>
#include <cmath>

namespace lf::control {
namespace {

// Scales the horizontal part of f down to at most `max_norm`; true when it did.
bool shorten_horizontal(Eigen::Vector3d& f, double max_norm) {
  const double norm = f.head<2>().norm();
  if (norm <= max_norm) return false;
  f.head<2>() *= max_norm / norm;
  return true;
}

}  // namespace

FlatnessMap::FlatnessMap(double mass, const FlatnessLimits& limits)
    : mass_(mass), limits_(limits) {}

Eigen::Vector3d FlatnessMap::limited_specific_force(Eigen::Vector3d f,
                                                    FlatnessOutput& output) const {
  const double max_force = limits_.max_thrust_to_weight * fleet::kGravity;  // per unit mass
  const double min_vertical = fleet::kGravity - limits_.max_downward_acceleration;
  if (f.z() < min_vertical) {
    f.z() = min_vertical;
    output.descent_limited = true;
  }
  if (f.z() > max_force) {
    f.z() = max_force;
    output.thrust_limited = true;
  }
  output.tilt_limited = shorten_horizontal(f, f.z() * std::tan(limits_.max_tilt));
  const double thrust_room = std::sqrt(std::max(0.0, max_force * max_force - f.z() * f.z()));
  output.thrust_limited = shorten_horizontal(f, thrust_room) || output.thrust_limited;
  return f;
}

FlatnessOutput FlatnessMap::attitude_for(const Eigen::Vector3d& acceleration,
                                         const Eigen::Vector3d& bias, double yaw,
                                         double yaw_rate) const {
  FlatnessOutput output;
  const Eigen::Vector3d f = limited_specific_force(
      acceleration + fleet::kGravity * Eigen::Vector3d::UnitZ() - bias, output);
  const double f_norm = f.norm();
  const Eigen::Vector3d body_z = f / f_norm;
  // Body z in the yaw-rotated frame: [cos(roll) sin(pitch), -sin(roll), cos(roll) cos(pitch)].
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector3d in_yaw_frame(c * body_z.x() + s * body_z.y(),
                                     -s * body_z.x() + c * body_z.y(), body_z.z());
  output.attitude.roll = std::asin(std::clamp(-in_yaw_frame.y(), -1.0, 1.0));
  output.attitude.pitch = std::atan2(in_yaw_frame.x(), in_yaw_frame.z());
  output.attitude.yaw_rate = yaw_rate;
  output.attitude.thrust = mass_ * f_norm;
  output.model_acceleration = f - fleet::kGravity * Eigen::Vector3d::UnitZ();
  return output;
}

Eigen::Vector3d body_z_axis(double roll, double pitch, double yaw) {
  const Eigen::Vector3d in_yaw_frame(std::cos(roll) * std::sin(pitch), -std::sin(roll),
                                     std::cos(roll) * std::cos(pitch));
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * in_yaw_frame.x() - s * in_yaw_frame.y(), s * in_yaw_frame.x() + c * in_yaw_frame.y(),
          in_yaw_frame.z()};
}

Eigen::Vector3d acceleration_from_attitude(const fleet::AttitudeCommand& attitude, double yaw,
                                           double mass) {
  return attitude.thrust / mass * body_z_axis(attitude.roll, attitude.pitch, yaw) -
         fleet::kGravity * Eigen::Vector3d::UnitZ();
}

}  // namespace lf::control
