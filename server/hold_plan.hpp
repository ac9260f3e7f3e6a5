// Holding: every robot brakes to a stop where it is, within its kind's acceleration limit, and
// holds there, or lands straight down. The plan of an emergency stop and of a replan that found
// nothing better.
#pragma once

#include <cstddef>

#include "planner/instance.hpp"
#include "planner/step_dynamics.hpp"
#include "server/fleet_plan.hpp"

namespace lf::server {

// From `at` moving at `velocity`, braking as hard as the acceleration bound allows until at rest:
// `steps` + 1 waypoints (without a bound, it stops at once).
planner::Path braking_path(const planner::StepDynamics& dynamics, const planner::Vec3& at,
                           const planner::Vec3& velocity, double dt, std::size_t steps);

// `base` gives the workspace, step and acceleration limit. The plan starts at the snapshot and is
// a timeout's ("hold" or "land").
FleetPlan hold_plan(const planner::Instance& base, const PlanningSnapshot& snapshot, bool land);

}  // namespace lf::server
