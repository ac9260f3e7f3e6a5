#include "control_agents/dead_reckoning.hpp"

#include <algorithm>
#include <cmath>

#include "control_agents/flatness_map.hpp"

namespace lf::control {

void DeadReckoning::start(fleet::TimeNs t, const EstimatedState& estimate) {
  const Eigen::Vector3d acceleration = started_ ? state_.acceleration : Eigen::Vector3d::Zero();
  started_ = true;
  time_ = t;
  state_ = estimate;
  state_.acceleration = acceleration;
  state_.yaw_rate = 0;
}

void DeadReckoning::command(fleet::TimeNs t, const Eigen::Vector3d& acceleration) {
  state_ = at(t);
  time_ = std::max(time_, t);
  state_.acceleration = acceleration;
}

EstimatedState DeadReckoning::at(fleet::TimeNs t) const {
  const double s = std::max(0.0, fleet::seconds(t - time_));
  EstimatedState next = state_;
  next.position += state_.velocity * s + 0.5 * state_.acceleration * s * s;
  next.velocity += state_.acceleration * s;
  return next;
}

Eigen::Vector3d AttitudeResponse::follow(const fleet::AttitudeCommand& command, double dt,
                                         double yaw, double mass) {
  const auto move = [&](double seconds) {
    const double reached = time_constant_ > 0 ? 1 - std::exp(-seconds / time_constant_) : 1.0;
    reached_.roll += (command.roll - reached_.roll) * reached;
    reached_.pitch += (command.pitch - reached_.pitch) * reached;
  };
  reached_.thrust = command.thrust;
  move(dt / 2);
  const Eigen::Vector3d midway = acceleration_from_attitude(reached_, yaw, mass);
  move(dt / 2);
  return midway;
}

}  // namespace lf::control
