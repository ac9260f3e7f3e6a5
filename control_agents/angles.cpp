#include "control_agents/angles.hpp"

#include <cmath>
#include <numbers>

namespace lf::control {

double wrap_angle(double angle) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const double wrapped = std::fmod(angle + std::numbers::pi, kTwoPi);
  return (wrapped < 0 ? wrapped + kTwoPi : wrapped) - std::numbers::pi;
}

double yaw_from_quaternion(const Eigen::Quaterniond& q) {
  // w^2 + x^2 - y^2 - z^2 rather than 1 - 2(y^2 + z^2): both arguments scale with |q|^2.
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()),
                    q.w() * q.w() + q.x() * q.x() - q.y() * q.y() - q.z() * q.z());
}

}  // namespace lf::control
