#include "server/goal_feasibility.hpp"

#include <sstream>
#include <variant>

namespace lf::server {

namespace {

// Goals exactly at a workspace bound are accepted; the static world and the spacing are judged
// exactly as the planner judges them (check_positions), so that it takes every goal accepted.
constexpr double kTolerance = 1e-9;

std::string field_of(std::size_t i) {
  return "goals[" + std::to_string(i) + "].position";
}

}  // namespace

GoalFeasibility::GoalFeasibility(const planner::Instance& fleet)
    : workspace_(fleet.workspace),
      radius_(fleet.agent_radius),
      static_world_(fleet.workspace, fleet.obstacles, fleet.octomap.get(), 2 * fleet.agent_radius) {
}

std::optional<GoalProblem> GoalFeasibility::check(
    const std::vector<FleetModel::GoalRequest>& goals, const std::vector<Goal>& alongside,
    const std::vector<ReportedObstacle>& reported) const {
  const double separation = 2 * radius_;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const Vec3& p = goals[i].position;
    if (auto problem = outside_workspace(p))
      return GoalProblem{field_of(i), field_of(i) + *problem};
    if (auto problem = in_static_world(p, reported))
      return GoalProblem{field_of(i), field_of(i) + ": " + *problem};
    std::ostringstream message;
    for (std::size_t j = 0; j < i; ++j) {
      const double apart = (p - goals[j].position).norm();
      if (apart >= separation) continue;
      message << field_of(i) << ": " << apart << " m from the goal of " << goals[j].robot
              << " (goals[" << j << "]); goals must be at least 2 * agent_radius = " << separation
              << " m apart";
      return GoalProblem{field_of(i), message.str()};
    }
    for (const Goal& other : alongside) {
      const double apart = (p - other.position).norm();
      if (apart >= separation) continue;
      message << field_of(i) << ": " << apart << " m from " << other.robot << "'s goal " << other.id
              << "; goals must be at least 2 * agent_radius = " << separation
              << " m apart (move or cancel that goal in the same request)";
      return GoalProblem{field_of(i), message.str()};
    }
  }
  return std::nullopt;
}

// A goal the robot's sphere cannot reach without leaving the workspace (a planar workspace fixes
// z), as "goals[i].position[axis]: ..." with the bounds it must keep.
std::optional<std::string> GoalFeasibility::outside_workspace(const Vec3& p) const {
  for (int axis = 0; axis < 3; ++axis) {
    const bool flat = workspace_.min[axis] == workspace_.max[axis];
    const double low = flat ? workspace_.min[axis] : workspace_.min[axis] + radius_;
    const double high = flat ? workspace_.max[axis] : workspace_.max[axis] - radius_;
    if (p[axis] >= low - kTolerance && p[axis] <= high + kTolerance) continue;
    std::ostringstream message;
    message << "[" << axis << "]: " << p[axis] << " is outside the workspace [" << low << ", "
            << high << "] (its bounds shrunk by the robot radius " << radius_ << ")";
    return message.str();
  }
  return std::nullopt;
}

std::optional<std::string> GoalFeasibility::in_static_world(
    const Vec3& p, const std::vector<ReportedObstacle>& reported) const {
  std::ostringstream message;
  const double clearance = static_world_(p, radius_);
  if (clearance < radius_) {
    message << clearance << " m from a static obstacle of the fleet file, within the robot radius "
            << radius_;
    return message.str();
  }
  for (const ReportedObstacle& obstacle : reported) {
    if (obstacle.moving()) continue;
    const double gap =
        std::visit([&](const auto& shape) { return world::distance_to(shape, p); }, obstacle.shape);
    if (gap >= radius_) continue;
    message << gap << " m from the reported obstacle \"" << obstacle.id
            << "\", within the robot radius " << radius_;
    return message.str();
  }
  return std::nullopt;
}

}  // namespace lf::server
