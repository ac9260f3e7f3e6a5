#include "server/goal_feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "server/planning_problem.hpp"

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
    : fleet_(fleet),
      static_world_(fleet_.workspace, fleet_.obstacles, fleet_.octomap.get(),
                    2 * fleet_.max_radius()) {}

world::RobotBody GoalFeasibility::body_at(const std::string& robot, const Vec3& p) const {
  planner::Instance one;
  one.workspace = fleet_.workspace;
  one.agent_radius = fleet_.agent_radius;
  one.agents.push_back(robot_task(fleet_, robot, p, p));
  return one.body_of(0);
}

std::optional<GoalProblem> GoalFeasibility::check(
    const std::vector<FleetModel::GoalRequest>& goals, const std::vector<Goal>& alongside,
    const std::vector<ReportedObstacle>& reported) const {
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const Vec3& p = goals[i].position;
    const world::RobotBody body = body_at(goals[i].robot, p);
    if (auto problem = outside_workspace(p, body))
      return GoalProblem{field_of(i), field_of(i) + *problem};
    if (auto problem = off_plane(goals[i].robot, p))
      return GoalProblem{field_of(i), field_of(i) + *problem};
    if (auto problem = in_static_world(p, body.radius, reported))
      return GoalProblem{field_of(i), field_of(i) + ": " + *problem};
    for (std::size_t j = 0; j < i; ++j) {
      const auto problem = too_close(p, body, goals[j].robot, goals[j].position);
      if (!problem) continue;
      return GoalProblem{field_of(i), field_of(i) + ": " + *problem + " from the goal of " +
                                          goals[j].robot + " (goals[" + std::to_string(j) + "])"};
    }
    for (const Goal& other : alongside) {
      const auto problem = too_close(p, body, other.robot, other.position);
      if (!problem) continue;
      return GoalProblem{field_of(i), field_of(i) + ": " + *problem + " from " + other.robot +
                                          "'s goal " + std::to_string(other.id) +
                                          " (move or cancel that goal in the same request)"};
    }
  }
  return std::nullopt;
}

// A ground robot's goal off the plane it stays in, as "goals[i].position[2]: ...".
std::optional<std::string> GoalFeasibility::off_plane(const std::string& robot,
                                                      const Vec3& p) const {
  const auto plane = ground_plane(fleet_, robot);
  if (!plane || std::abs(p.z() - *plane) <= kTolerance) return std::nullopt;
  std::ostringstream message;
  message << "[2]: " << p.z() << " is off the plane z = " << *plane << " of " << robot
          << ", a ground robot, which stays in its start's plane";
  return message.str();
}

// Why the robot's body at `p` and `other`'s at `q` would not keep apart, or nothing.
std::optional<std::string> GoalFeasibility::too_close(const Vec3& p, const world::RobotBody& body,
                                                      const std::string& other,
                                                      const Vec3& q) const {
  const world::RobotBody other_body = body_at(other, q);
  if (world::bodies_apart(body, p, other_body, q)) return std::nullopt;
  std::ostringstream message;
  message << (p - q).norm() << " m, too close: goals must keep the robots' bodies apart (radii "
          << body.radius << " + " << other_body.radius << " = " << body.radius + other_body.radius
          << " m apart";
  if (body.kind != other_body.kind)
    message << ", or the multirotor above the ground robot's height plus its radius";
  message << ")";
  return message.str();
}

// A goal the robot's body cannot reach without leaving the workspace (a planar workspace fixes
// z; a ground robot's z is not shrunk), as "goals[i].position[axis]: ..." with its bounds.
std::optional<std::string> GoalFeasibility::outside_workspace(const Vec3& p,
                                                              const world::RobotBody& body) const {
  const planner::Workspace& workspace = fleet_.workspace;
  for (int axis = 0; axis < 3; ++axis) {
    const bool flat = workspace.min[axis] == workspace.max[axis];
    const bool unshrunk = flat || (axis == 2 && body.kind == world::RobotKind::ground);
    const double low = unshrunk ? workspace.min[axis] : workspace.min[axis] + body.radius;
    const double high = unshrunk ? workspace.max[axis] : workspace.max[axis] - body.radius;
    if (p[axis] >= low - kTolerance && p[axis] <= high + kTolerance) continue;
    std::ostringstream message;
    message << "[" << axis << "]: " << p[axis] << " is outside the workspace [" << low << ", "
            << high << "] (its bounds shrunk by the robot radius " << body.radius << ")";
    return message.str();
  }
  return std::nullopt;
}

std::optional<std::string> GoalFeasibility::in_static_world(
    const Vec3& p, double radius, const std::vector<ReportedObstacle>& reported) const {
  std::ostringstream message;
  const double clearance = static_world_(p, radius);
  if (clearance < radius) {
    message << clearance << " m from a static obstacle of the fleet file, within the robot radius "
            << radius;
    return message.str();
  }
  for (const ReportedObstacle& obstacle : reported) {
    if (obstacle.moving()) continue;
    const double gap =
        std::visit([&](const auto& shape) { return world::distance_to(shape, p); }, obstacle.shape);
    if (gap >= radius) continue;
    message << gap << " m from the reported obstacle \"" << obstacle.id
            << "\", within the robot radius " << radius;
    return message.str();
  }
  return std::nullopt;
}

}  // namespace lf::server
