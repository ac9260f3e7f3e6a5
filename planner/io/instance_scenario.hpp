// The planner's Instance from a fleet or instance file's Scenario (scenario/scenario.hpp), and
// back for writing: field by field, with the planner's default max_acceleration where the file
// leaves it out (planner/step_dynamics.hpp).
#pragma once

#include "planner/instance.hpp"
#include "scenario/scenario.hpp"

namespace lf::planner {

Instance to_instance(const scenario::Scenario& scenario);
// Writes max_acceleration explicitly, so the file reads back to the same instance.
scenario::Scenario to_scenario(const Instance& instance);

}  // namespace lf::planner
