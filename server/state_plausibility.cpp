#include "server/state_plausibility.hpp"

#include <sstream>

namespace lf::server {
namespace {

std::string problem(const char* field, double value, const std::string& why) {
  std::ostringstream text;
  text << "RobotState." << field << ": " << value << " " << why;
  return text.str();
}

}  // namespace

std::optional<std::string> implausible(const fleet::RobotState& state,
                                       const planner::Workspace& workspace,
                                       const PlausibleState& limits) {
  static constexpr const char* kAxes[] = {"position.x", "position.y", "position.z"};
  for (int axis = 0; axis < 3; ++axis) {
    const double p = state.position[axis];
    const double outside =
        std::max(workspace.min[axis] - p, p - workspace.max[axis]) - limits.workspace_slack_m;
    if (outside > 0) {
      std::ostringstream why;
      why << "is " << outside + limits.workspace_slack_m << " m outside the workspace";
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

}  // namespace lf::server
