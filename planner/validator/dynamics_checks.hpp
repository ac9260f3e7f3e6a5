// The validator's checks of an instance's acceleration bounds (Instance::max_acceleration and each
// kind's own): the velocity change of every agent at every step, and clearance along the curve the
// robots fly (the quadratic B-spline of the waypoints, docs/planner.md "Plans a robot can fly").
// Obstacles are checked apart from the planner's own geometry: curves are sampled and the gaps
// between samples bounded by the curve's constant second derivative, subdividing until a contact
// is certain or excluded. Pairs are judged by world/robot_body.hpp's exact piece check, the one
// definition of mixed bodies, and their distance reported by the same subdivision.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/instance.hpp"
#include "planner/validator/validator.hpp"

namespace lf::planner::validation {

// Instance problems of the bounds themselves: a negative or non-finite limit (max_acceleration or a
// kind's own), a missing step duration, a start velocity that is not finite or faster than the
// agent's step d_i / step_duration.
void check_dynamics_parameters(const Instance& instance, std::vector<Violation>& out);

// When some agent's kind has a positive limit (max_acceleration_of): per limited agent and step,
// |w_{k+1} - 2 w_k + w_{k-1}| <= a_kind dt^2 (w_{-1} from the start velocity, resting after the
// last waypoint); every agent's flown curve keeps its own radius from the static obstacles, and
// each pair's curves keep their bodies apart (world::bodies_pieces_apart). `usable` are the agents
// whose paths passed the shape checks (all of one length).
void check_dynamics(const Instance& instance, const AgentGeometry& geometry,
                    const std::vector<Path>& paths, const std::vector<std::size_t>& usable,
                    std::vector<Violation>& out);

}  // namespace lf::planner::validation
