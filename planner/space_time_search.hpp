// A* over (position, step) for one agent among others' fixed trajectories, with the same
// rotational motion primitives as the team search: the repair step of large neighbourhood search
// (Li et al., IJCAI 2021) and of warm starts, in continuous space.
#pragma once

#include <chrono>
#include <optional>

#include "planner/successor_cache.hpp"
#include "planner/trajectory_table.hpp"

namespace lf::planner {

struct SpaceTimeLimits {
  int max_steps = 0;       // the path may not be longer than this
  int max_expansions = 0;  // search effort cap
  std::chrono::steady_clock::time_point deadline;
};

// The quickest path (fewest steps until it rests within r_t of the goal for good) from `start`,
// or nothing within the limits. `before_start` is the position a step before the start (for the
// acceleration bound: TrajectoryTable::before_start).
std::optional<Path> find_space_time_path(int agent, const Vec3& before_start, const Vec3& start,
                                         const Instance& instance, SuccessorCache& successors,
                                         TrajectoryTable& others, const SpaceTimeLimits& limits);

}  // namespace lf::planner
