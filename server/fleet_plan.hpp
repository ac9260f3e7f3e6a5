// The plan the server dispatches to the whole fleet, and how to read it: where and how fast each
// robot is due at a step, and what is left of a path from a step on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/instance.hpp"
#include "planner/planner.hpp"
#include "server/fleet_model.hpp"

namespace lf::server {

// One dispatched plan for the fleet: a path per robot, waypoint k due at t0 + k * dt.
struct FleetPlan {
  std::uint64_t plan_id = 0;
  TimeMs t0_ms = 0;
  double dt = 0.2;
  std::vector<std::string> robots;
  std::vector<planner::Path> paths;
  // Each robot's velocity where its curve begins, half a step before t0 (fleet::PlanMessage);
  // empty: all at rest.
  std::vector<planner::Vec3> start_velocities;
  // How it came about: "solved", "partial", "kept" (the last plan, still clear), "hold".
  std::string origin;
  planner::PlanStatus status = planner::PlanStatus::solved;
  double solve_ms = 0;
  int sum_of_costs = 0;
  bool reused = false;
  bool hedges_dropped = false;  // no plan clear of the hedges was found in time
  std::string message;          // the planner's, on failure
  // Robots this plan takes to a refuge near their goal instead: a person will cross the goal
  // within the prediction (planner goal_refuge.hpp). They go on once it is clear.
  std::vector<std::string> refuges;
};

// Whether the plan is for exactly the snapshot's robots, in its order.
bool covers(const FleetPlan& plan, const PlanningSnapshot& snapshot);
// The step the plan is on at `t` (0 before it starts), whole.
std::size_t step_at(const FleetPlan& plan, TimeMs t);
// Where a path is `step` steps in (fractional: between its waypoints), and at its ends before
// and after.
planner::Vec3 position_on(const planner::Path& path, double step);
// Waypoints from..until of a path, the last one repeated past its end.
planner::Path steps_between(const planner::Path& path, std::size_t from, std::size_t until);
// The path from waypoint k on (its last waypoint alone past its end).
planner::Path suffix_from(const planner::Path& path, std::size_t k);
// The velocity into waypoint k of a robot's path: the step before it, or the plan's start
// velocity at k = 0, and rest after the path's end.
planner::Vec3 velocity_into(const FleetPlan& plan, std::size_t robot, std::size_t k);

}  // namespace lf::server
