#include "control_agents/velocity_integrator.hpp"

#include <algorithm>

namespace lf::control {
namespace {

Eigen::Vector2d limit_norm(const Eigen::Vector2d& v, double max_norm) {
  const double norm = v.norm();
  return norm > max_norm ? Eigen::Vector2d(v * (max_norm / norm)) : v;
}

}  // namespace

VelocityIntegrator::VelocityIntegrator(const GroundLimits& limits) : limits_(limits) {}

const Eigen::Vector2d& VelocityIntegrator::step(const Eigen::Vector2d& acceleration,
                                                const Eigen::Vector2d& measured_velocity,
                                                double dt) {
  // A robot that cannot follow (wheel slip, obstacle) must not let the command wind up.
  const Eigen::Vector2d base =
      measured_velocity + limit_norm(command_ - measured_velocity, limits_.max_velocity_lead);
  command_ =
      limit_norm(base + limit_norm(acceleration, limits_.max_acceleration) * std::max(dt, 0.0),
                 limits_.max_speed);
  return command_;
}

const Eigen::Vector2d& VelocityIntegrator::brake(double dt) {
  const double speed = command_.norm();
  const double slower = std::max(0.0, speed - limits_.max_acceleration * std::max(dt, 0.0));
  command_ = speed > 0 ? Eigen::Vector2d(command_ * (slower / speed)) : Eigen::Vector2d::Zero();
  return command_;
}

}  // namespace lf::control
