// The validator's checks between agents: starts and goals apart, and every pair apart along the
// synchronous straight moves of a solution, each pair by its own bodies (world/robot_body.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planner/instance.hpp"
#include "planner/validator/validator.hpp"

namespace lf::planner::validation {

// Two starts (or two goals, as `position` picks) where the agents' bodies would overlap.
void check_spacing(const Instance& instance, const char* which, Vec3 AgentTask::*position,
                   std::vector<Violation>& out);

// Every pair of `usable` agents apart over every synchronous step their paths share.
void check_agent_pairs(const Instance& instance, const std::vector<Path>& paths,
                       const std::vector<std::size_t>& usable, std::vector<Violation>& out);

// Whether agents i and j are measured apart horizontally: unless both are multirotors.
bool measured_flat(const Instance& instance, std::size_t i, std::size_t j);

// "0.3 m apart", with " horizontally" when a mixed pair is measured so.
std::string apart_words(const Instance& instance, std::size_t i, std::size_t j, double distance);

// What the pair had to keep: "closer than 2 * agent_radius = 0.4" for a uniform pair, else their
// radii and, for a multirotor and a ground robot, the height the multirotor must keep above.
std::string limit_words(const Instance& instance, std::size_t i, std::size_t j);

}  // namespace lf::planner::validation
