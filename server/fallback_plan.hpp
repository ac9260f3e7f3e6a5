// What the fleet flies when a replan finds no plan: the current one while it is still clear of
// the obstacles as they are now (from where the robots should be on it), or else a hold.
#pragma once

#include <vector>

#include "planner/instance.hpp"
#include "planner/replan.hpp"
#include "server/fleet_plan.hpp"

namespace lf::server {

// What is left of `current` for the snapshot's robots from the step it is on; empty when it
// does not cover them.
std::vector<planner::Path> remainder_of(const FleetPlan& current, const PlanningSnapshot& snapshot);

// `instance`: the problem the replan was given; `base` the workspace, step and limits for a hold.
// The result carries the replan's status and message.
FleetPlan fallback_plan(const FleetPlan& current, const planner::Instance& base,
                        const planner::Instance& instance, const PlanningSnapshot& snapshot,
                        const planner::ReplanResult& result);

}  // namespace lf::server
