#include "server/planning_problem.hpp"

#include <algorithm>
#include <variant>

namespace lf::server {

namespace {

// Moving obstacles are spheres or cylinders (the API refuses moving boxes).
std::optional<planner::MovingObstacle> as_moving(const ReportedObstacle& reported) {
  planner::MovingObstacle moving;
  moving.id = reported.id;
  moving.velocity = reported.velocity;
  if (const auto* sphere = std::get_if<planner::SphereObstacle>(&reported.shape)) {
    moving.shape = *sphere;
  } else if (const auto* cylinder = std::get_if<planner::CylinderObstacle>(&reported.shape)) {
    moving.shape = *cylinder;
  } else {
    return std::nullopt;
  }
  return moving;
}

}  // namespace

planner::Instance planning_problem(const planner::Instance& base, const PlanningSnapshot& snapshot,
                                   const MovingPrediction& prediction) {
  planner::Instance instance = base;
  instance.agents.clear();
  for (const auto& robot : snapshot.robots)
    instance.agents.push_back({robot.id, robot.position, robot.goal});
  // A lost robot may still be there: others keep clear of where it was last seen.
  for (const Vec3& position : snapshot.lost_robots)
    instance.obstacles.push_back(planner::SphereObstacle{position, base.agent_radius});
  for (const auto& reported : snapshot.obstacles) {
    if (!reported.moving()) {
      instance.obstacles.push_back(reported.shape);
      continue;
    }
    auto moving = as_moving(reported);
    if (!moving) continue;
    moving->radius_growth = std::max(0.0, prediction.radius_growth);
    std::visit([&](auto& shape) { shape.radius += std::max(0.0, prediction.margin); },
               moving->shape);
    if (prediction.hold_seconds > 0 && moving->velocity.squaredNorm() > 0) {
      planner::MovingObstacle held = *moving;
      held.id += " (held)";
      held.velocity = Vec3::Zero();
      held.horizon = prediction.hold_seconds;
      instance.moving_obstacles.push_back(std::move(held));
    }
    instance.moving_obstacles.push_back(std::move(*moving));
  }
  return instance;
}

}  // namespace lf::server
