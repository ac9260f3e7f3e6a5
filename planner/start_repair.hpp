// Makes a slightly infeasible configuration feasible before planning: tracking error can leave
// robots closer than their bodies allow or inside an obstacle's clearance. LF's section "Feedback
// Loop Integration" adds small geometric noise until the configuration is feasible; this does so
// with seeded displacements, smallest first, within a bound per robot.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/agent_classes.hpp"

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

// Moves infeasible starts (modifying `instance`) until every start is valid, clear of the others'
// bodies and clear of the moving obstacles, moving no agent farther than `max_displacement` from
// the nearest point inside the workspace (a start outside is brought in first, however far out).
RepairOutcome repair_starts(Instance& instance, const AgentClasses& classes,
                            double max_displacement, std::uint64_t seed);

}  // namespace lf::planner
