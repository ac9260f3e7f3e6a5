// LaCAM's high-level search: depth-first over configurations, generating one successor at a time
// with PIBT under lazily expanded constraints. Okumura, "LaCAM", AAAI 2023; in continuous space as
// in LF's section "Search with Rotational Motion Primitives".
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

#include "planner/hnode.hpp"
#include "planner/motion_primitives.hpp"
#include "planner/pibt.hpp"
#include "planner/successor_cache.hpp"

namespace lf::planner {

using Clock = std::chrono::steady_clock;

struct LacamStats {
  std::size_t high_level_nodes = 0;
  std::size_t low_level_nodes = 0;
};

class Lacam {
 public:
  Lacam(const Instance& instance, SuccessorCache& successors, std::uint64_t seed,
        double duplicate_cell);

  // Configurations from the starts to one where every agent is within r_t of its goal, or nothing
  // when the deadline passes first (or the reachable space is exhausted).
  std::optional<std::vector<std::vector<Vec3>>> solve(Clock::time_point deadline);
  const LacamStats& stats() const { return stats_; }

 private:
  const std::vector<Candidate>& candidates(int agent, const Vec3& position) {
    return successors_.successors(agent, position);
  }
  HNode* make_node(std::vector<Vec3> config, const HNode* parent);
  bool at_goal(int agent, const Vec3& position) const;
  bool all_at_goals(const std::vector<Vec3>& config) const;
  // At goals, and none of the moving obstacles will come for an agent resting there.
  bool finished(const HNode& node) const;
  // Time is part of a configuration only while moving obstacles are predicted.
  int time_key(int depth) const {
    return moving_.empty() ? 0 : std::min(depth, moving_.horizon_steps());
  }
  void expand_search_tree(HNode& node, std::int32_t low);

  const Instance& instance_;
  SuccessorCache& successors_;
  std::mt19937_64 rng_;
  double duplicate_cell_;
  int agents_;
  MovingObstacles moving_;
  Pibt pibt_;
  static constexpr std::size_t kMaxLowLevelNodes = 4'000'000;  // about 160 MB
  std::vector<std::unique_ptr<HNode>> nodes_;
  LNodeArena low_nodes_;
  std::unordered_map<ConfigKey, HNode*, ConfigKeyHash> explored_;
  LacamStats stats_;
};

}  // namespace lf::planner
