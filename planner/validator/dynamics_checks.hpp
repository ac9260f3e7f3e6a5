// The validator's checks of an instance's acceleration bound (Instance::max_acceleration): the
// velocity change of every agent at every step, and clearance along the curve the robots fly
// (the quadratic B-spline of the waypoints, docs/planner.md "Plans a robot can fly"). Written
// apart from the planner's own geometry: curves are sampled and the gaps between samples bounded
// by the curve's constant second derivative, subdividing until a contact is certain or excluded.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/instance.hpp"
#include "planner/validator/validator.hpp"

namespace lf::planner::validation {

// Instance problems of the bound itself: a negative or non-finite limit, a missing step duration,
// a start velocity that is not finite or faster than travel_distance / step_duration.
void check_dynamics_parameters(const Instance& instance, std::vector<Violation>& out);

// With a positive max_acceleration: per agent and step, |w_{k+1} - 2 w_k + w_{k-1}| <= a dt^2
// (w_{-1} from the start velocity, resting after the last waypoint); the flown curves keep 2r
// between agents and r from the static obstacles. `usable` are the agents whose paths passed the
// shape checks (all of one length). `names[i]` names agent i in messages.
void check_dynamics(const Instance& instance, const StaticGeometry& geometry,
                    const std::vector<Path>& paths, const std::vector<std::size_t>& usable,
                    const std::vector<std::string>& names, std::vector<Violation>& out);

}  // namespace lf::planner::validation
