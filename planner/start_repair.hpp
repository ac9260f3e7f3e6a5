// Makes a slightly infeasible configuration feasible before planning: tracking error can leave
// robots closer than 2r or inside an obstacle's clearance. LF's section "Feedback Loop
// Integration" adds small geometric noise until the configuration is feasible; this does so with
// seeded displacements, smallest first, within a bound per robot.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/clearance_field.hpp"

namespace lf::planner {

struct Displacement {
  int agent;
  Vec3 from;
  Vec3 to;
  double distance() const { return (to - from).norm(); }
};

struct RepairOutcome {
  bool feasible = false;
  std::vector<Displacement> moved;
  std::string message;  // names the agent that could not be repaired
};

// Moves infeasible starts (modifying `instance`) until every start is valid, 2r from the others and
// clear of the moving obstacles, moving no agent farther than `max_displacement` from the nearest
// point inside the workspace (a start outside is brought in first, however far out).
RepairOutcome repair_starts(Instance& instance, const ClearanceField& field,
                            double max_displacement, std::uint64_t seed);

}  // namespace lf::planner
