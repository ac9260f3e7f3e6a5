#include "server/hold_plan.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "server/planning_problem.hpp"

namespace lf::server {

using planner::Path;
using planner::Vec3;

Path braking_path(const planner::StepDynamics& dynamics, const Vec3& at, const Vec3& velocity,
                  double dt, std::size_t steps) {
  Path path{at};
  Vec3 previous = dynamics.previous_of(at, velocity, dt);
  while (path.size() < steps + 1) {
    const Vec3 next = dynamics.limited() ? dynamics.brake(previous, path.back()) : path.back();
    previous = path.back();
    path.push_back(next);
  }
  return path;
}

FleetPlan hold_plan(const planner::Instance& base, const PlanningSnapshot& snapshot, bool land) {
  FleetPlan plan;
  plan.t0_ms = snapshot.taken_ms;
  plan.dt = base.step_duration;
  plan.origin = land ? "land" : "hold";
  plan.status = planner::PlanStatus::timeout;
  // Each robot brakes and lands as its own body, speed and kind allow (a mixed fleet's differ).
  planner::Instance robots = base;
  robots.agents.clear();
  for (const auto& robot : snapshot.robots)
    robots.agents.push_back(robot_task(base, robot.id, robot.position, robot.position));
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i) {
    const auto& robot = snapshot.robots[i];
    const planner::StepDynamics dynamics = planner::StepDynamics::of(robots, i);
    const double step = robots.step_of(i);
    plan.robots.push_back(robot.id);
    // A moving robot cannot stop at once: it brakes, then holds (or lands) there.
    const bool flies = robots.kind_of(i) == planner::RobotKind::multirotor;
    Vec3 velocity = dynamics.limited() ? robot.velocity : Vec3::Zero();
    if (!flies) velocity.z() = 0;  // ground robots stay on their plane
    Path path{robot.position};
    if (dynamics.limited()) {
      const auto braking_steps =
          static_cast<std::size_t>(std::ceil(step / dynamics.max_change)) + 1;
      path = braking_path(dynamics, robot.position, velocity, plan.dt, braking_steps);
    }
    plan.start_velocities.push_back(velocity);
    // Ground robots are down already.
    const double floor_z = base.workspace.min.z() + robots.radius_of(i);
    while (land && flies && !base.workspace.planar() && path.back().z() > floor_z + 1e-9) {
      Vec3 next = path.back();
      next.z() = std::max(floor_z, next.z() - step);
      path.push_back(next);
    }
    plan.paths.push_back(std::move(path));
  }
  return plan;
}

}  // namespace lf::server
