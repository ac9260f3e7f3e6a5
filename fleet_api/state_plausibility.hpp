// Whether a robot state read off the network can be a robot's at all: within bounds (the
// workspace, give or take a metre, when the reader knows it), at speeds and accelerations no
// robot of a fleet reaches, with a tracking error and an uncertainty of sane size. The readers
// of lf/robot_state take no other: lf-server's fleet model, and each agent for its neighbours
// (issue 31, hostile samples). NaN is refused at the wire already, but 1e300 is finite.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "fleet_api/robot_messages.hpp"

namespace lf::fleet {

struct PlausibleState {
  double bounds_slack_m = 1.0;  // how far outside the bounds a position may lie
  double max_speed_mps = 20.0;  // beyond any robot of a fleet (multirotors: 0.5 to 2)
  double max_acceleration_mps2 = 200.0;
  double max_error_m = 1000.0;  // tracking error and position uncertainty
};

// A box no fleet leaves: 100 km each way.
inline constexpr double kMaxCoordinate = 1e5;

// What makes `state` implausible, naming the field ("RobotState.position.z: -1e+06 is 1e+06 m
// outside the bounds"), or nothing. Without bounds, the box of kMaxCoordinate.
inline std::optional<std::string> implausible(
    const RobotState& state,
    const Eigen::Vector3d& min = Eigen::Vector3d::Constant(-kMaxCoordinate),
    const Eigen::Vector3d& max = Eigen::Vector3d::Constant(kMaxCoordinate),
    const PlausibleState& limits = {}) {
  const auto problem = [](const char* field, double value, const std::string& why) {
    std::ostringstream text;
    text << "RobotState." << field << ": " << value << " " << why;
    return text.str();
  };
  static constexpr const char* kAxes[] = {"position.x", "position.y", "position.z"};
  for (int axis = 0; axis < 3; ++axis) {
    const double p = state.position[axis];
    const double outside = std::max(min[axis] - p, p - max[axis]);
    if (outside > limits.bounds_slack_m) {
      std::ostringstream why;
      why << "is " << outside << " m outside the bounds";
      return problem(kAxes[axis], p, why.str());
    }
  }
  if (state.velocity.norm() > limits.max_speed_mps)
    return problem("velocity", state.velocity.norm(), "m/s is faster than any robot flies");
  if (state.acceleration.norm() > limits.max_acceleration_mps2)
    return problem("acceleration", state.acceleration.norm(), "m/s^2 is beyond any robot");
  if (!(state.tracking_error >= 0 && state.tracking_error <= limits.max_error_m))
    return problem("tracking_error", state.tracking_error, "m is not a distance off a plan");
  if (state.position_uncertainty > limits.max_error_m)
    return problem("position_uncertainty", state.position_uncertainty, "m is beyond any estimate");
  return std::nullopt;
}

}  // namespace lf::fleet
