// Goals the fleet can reach, checked when they are set (docs/api.md, set_goals): inside the
// workspace shrunk by the robot's own radius r_i, r_i clear of the static world (the fleet file's
// obstacles and map, and reported obstacles that do not move), and the robots' bodies apart
// (world/robot_body.hpp) from every other goal pursued alongside them. LF's planner takes goals
// only on these terms, so one accepted that broke them would make every replan fail instead of
// being refused with the field named.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "server/fleet_model.hpp"
#include "world/obstacle_distance.hpp"

namespace lf::server {

struct GoalProblem {
  std::string field;  // JSON path, e.g. goals[2].position
  std::string message;
};

class GoalFeasibility {
 public:
  explicit GoalFeasibility(const planner::Instance& fleet);

  // The first goal of `goals` (a set_goals request, its robots unique) that the fleet cannot
  // reach beside `alongside` (FleetModel::goals_alongside) with `reported` obstacles, or none.
  std::optional<GoalProblem> check(const std::vector<FleetModel::GoalRequest>& goals,
                                   const std::vector<Goal>& alongside,
                                   const std::vector<ReportedObstacle>& reported) const;

 private:
  // The robot's body with its centre at `p` (a ground robot's default top: p.z + r_i).
  world::RobotBody body_at(const std::string& robot, const Vec3& p) const;
  std::optional<std::string> outside_workspace(const Vec3& p, const world::RobotBody& body) const;
  std::optional<std::string> off_plane(const std::string& robot, const Vec3& p) const;
  std::optional<std::string> in_static_world(const Vec3& p, double radius,
                                             const std::vector<ReportedObstacle>& reported) const;
  std::optional<std::string> too_close(const Vec3& p, const world::RobotBody& body,
                                       const std::string& other, const Vec3& q) const;

  planner::Instance fleet_;  // the fleet file: workspace, defaults and each robot's own body
  world::ObstacleDistance static_world_;
};

}  // namespace lf::server
