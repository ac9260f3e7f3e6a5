// A low-level search node of LaCAM: constraints fixing the next positions of some agents.
// Okumura, "LaCAM: Search-Based Algorithm for Quick Multi-Agent Pathfinding", AAAI 2023.
#pragma once

#include <vector>

#include "planner/pibt.hpp"

namespace lf::planner {

struct LNode {
  // Constraints in the order of the high-level node's agent order; depth == size().
  std::vector<Pibt::Constraint> constraints;

  std::size_t depth() const { return constraints.size(); }
  LNode child(int agent, const Vec3& position) const {
    LNode next{constraints};
    next.constraints.push_back({agent, position});
    return next;
  }
};

}  // namespace lf::planner
