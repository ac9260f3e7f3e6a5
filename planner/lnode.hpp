// Low-level search nodes of LaCAM: constraints fixing the next positions of some agents, kept as
// a tree of single constraints in one arena per search (children share their parent's prefix),
// so a search that generates millions of them neither copies nor frees them one by one. The arena
// grows in fixed blocks: one vector doubling past half a million nodes would copy it all at once,
// long enough to overrun a search's deadline (docs/planner.md).
// Okumura, "LaCAM: Search-Based Algorithm for Quick Multi-Agent Pathfinding", AAAI 2023.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "planner/pibt.hpp"

namespace lf::planner {

class LNodeArena {
 public:
  static constexpr std::int32_t kRoot = -1;  // the empty constraint set

  // A child of `parent` adding "agent goes to position"; returns its index.
  std::int32_t add(std::int32_t parent, int agent, const Vec3& position) {
    if (size_ % kBlockSize == 0) blocks_.push_back(std::make_unique_for_overwrite<Block>());
    const auto index = static_cast<std::int32_t>(size_++);
    at(index) = {parent, depth(parent) + 1, {agent, position}};
    return index;
  }
  int depth(std::int32_t node) const { return node == kRoot ? 0 : at(node).depth; }
  std::size_t size() const { return size_; }
  // The node's constraints from the root down, into `out`.
  void constraints(std::int32_t node, std::vector<Pibt::Constraint>& out) const {
    out.resize(depth(node));
    for (std::int32_t n = node; n != kRoot; n = at(n).parent) {
      out[at(n).depth - 1] = at(n).constraint;
    }
  }

 private:
  struct Node {
    std::int32_t parent;
    int depth;
    Pibt::Constraint constraint;
  };
  static constexpr std::size_t kBlockSize = 1 << 16;
  using Block = std::array<Node, kBlockSize>;
  Node& at(std::int32_t i) { return (*blocks_[i / kBlockSize])[i % kBlockSize]; }
  const Node& at(std::int32_t i) const { return (*blocks_[i / kBlockSize])[i % kBlockSize]; }

  std::vector<std::unique_ptr<Block>> blocks_;
  std::size_t size_ = 0;
};

}  // namespace lf::planner
