// Low-level search nodes of LaCAM: constraints fixing the next positions of some agents, kept as
// a tree of single constraints in one arena per search (children share their parent's prefix),
// so a search that generates millions of them neither copies nor frees them one by one.
// Okumura, "LaCAM: Search-Based Algorithm for Quick Multi-Agent Pathfinding", AAAI 2023.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/pibt.hpp"

namespace lf::planner {

class LNodeArena {
 public:
  static constexpr std::int32_t kRoot = -1;  // the empty constraint set

  // A child of `parent` adding "agent goes to position"; returns its index.
  std::int32_t add(std::int32_t parent, int agent, const Vec3& position) {
    nodes_.push_back({parent, depth(parent) + 1, {agent, position}});
    return static_cast<std::int32_t>(nodes_.size() - 1);
  }
  int depth(std::int32_t node) const { return node == kRoot ? 0 : nodes_[node].depth; }
  std::size_t size() const { return nodes_.size(); }
  // The node's constraints from the root down, into `out`.
  void constraints(std::int32_t node, std::vector<Pibt::Constraint>& out) const {
    out.resize(depth(node));
    for (std::int32_t n = node; n != kRoot; n = nodes_[n].parent) {
      out[nodes_[n].depth - 1] = nodes_[n].constraint;
    }
  }

 private:
  struct Node {
    std::int32_t parent;
    int depth;
    Pibt::Constraint constraint;
  };
  std::vector<Node> nodes_;
};

}  // namespace lf::planner
