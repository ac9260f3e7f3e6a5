// Turns what the server knows into the planner's problem: the configured workspace and static map,
// robots as agents, lost robots and reported obstacles as static or moving obstacles.
#pragma once

#include "planner/instance.hpp"
#include "server/fleet_model.hpp"

namespace lf::server {

// `base` carries the workspace, static obstacles, map and the planner's parameters; its agents
// are ignored. Agents follow snapshot.robots in order. Moving obstacles are predicted with their
// radius growing by `radius_growth` (m/s): the uncertainty of a constant-velocity guess, and
// `margin` (m) larger from the start.
planner::Instance planning_problem(const planner::Instance& base, const PlanningSnapshot& snapshot,
                                   double radius_growth, double margin = 0);

}  // namespace lf::server
