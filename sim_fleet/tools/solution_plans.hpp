// Plans from an lf-plan solution, for the server stand-in lf-play-plan: each robot's path as a
// PlanMessage whose waypoint k is due at t0 + k dt on the fleet clock.
#pragma once

#include <cstdint>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "planner/io/instance_json.hpp"
#include "scenario/scenario.hpp"

namespace lf::sim {

struct PlanTiming {
  fleet::TimeNs t0 = 0;
  double dt = 0.2;  // seconds per step, the instance's step_duration unless told otherwise
  std::uint64_t plan_id = 1;
};

// One plan per path, in the solution's order. Throws std::invalid_argument naming the problem:
// an unsolved solution, a robot the instance does not have (or has twice), a path that does not
// start within the target radius of the robot's start, or more waypoints than a plan can carry.
std::vector<fleet::PlanMessage> plans_from_solution(const scenario::Scenario& instance,
                                                    const planner::Solution& solution,
                                                    const PlanTiming& timing);

}  // namespace lf::sim
