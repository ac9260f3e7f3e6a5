#include "server/hold_plan.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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
  const double floor_z = base.workspace.min.z() + base.agent_radius;
  const planner::StepDynamics dynamics = planner::StepDynamics::of(base);
  for (const auto& robot : snapshot.robots) {
    plan.robots.push_back(robot.id);
    // A moving robot cannot stop at once: it brakes, then holds (or lands) there.
    Vec3 velocity = dynamics.limited() ? robot.velocity : Vec3::Zero();
    if (base.workspace.planar()) velocity.z() = 0;
    Path path{robot.position};
    if (dynamics.limited()) {
      const double top_speed = base.travel_distance / base.step_duration;
      const auto braking_steps = static_cast<std::size_t>(std::ceil(top_speed * base.step_duration /
                                                                    dynamics.max_change)) +
                                 1;
      path = braking_path(dynamics, robot.position, velocity, plan.dt, braking_steps);
    }
    plan.start_velocities.push_back(velocity);
    while (land && !base.workspace.planar() && path.back().z() > floor_z + 1e-9) {
      Vec3 next = path.back();
      next.z() = std::max(floor_z, next.z() - base.travel_distance);
      path.push_back(next);
    }
    plan.paths.push_back(std::move(path));
  }
  return plan;
}

}  // namespace lf::server
