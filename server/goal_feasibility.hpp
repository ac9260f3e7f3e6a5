// Goals the fleet can reach, checked when they are set (docs/api.md, set_goals): inside the
// workspace shrunk by the robot radius r, r clear of the static world (the fleet file's obstacles
// and map, and reported obstacles that do not move), and 2r from every other goal pursued
// alongside them. LF's planner takes goals only on these terms, so one accepted that broke them
// would make every replan fail instead of being refused with the field named.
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
  std::optional<std::string> outside_workspace(const Vec3& p) const;
  std::optional<std::string> in_static_world(const Vec3& p,
                                             const std::vector<ReportedObstacle>& reported) const;

  planner::Workspace workspace_;
  double radius_;
  world::ObstacleDistance static_world_;
};

}  // namespace lf::server
