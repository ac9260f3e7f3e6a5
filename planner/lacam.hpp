// LaCAM's high-level search: depth-first over configurations, generating one successor at a time
// with PIBT under lazily expanded constraints. Okumura, "LaCAM", AAAI 2023; in continuous space as
// in LF's section "Search with Rotational Motion Primitives".
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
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
  std::size_t pruned = 0;     // children cut by the cost bound
  std::size_t trapped = 0;    // dead ends: an agent with no step clear of the moving obstacles
  std::size_t set_aside = 0;  // failed successors after which the node went to the open's bottom
};

struct LacamOptions {
  // Monte-Carlo successor generation: PIBT runs per expansion, the first best-first and the rest
  // with perturbed candidate orders; the configuration with the least estimated cost to go is kept.
  int monte_carlo_samples = 1;
  // Branch and bound: configurations whose cost so far plus a lower bound of the cost to go
  // reaches this (a known solution's sum of costs) are not searched.
  int cost_bound = std::numeric_limits<int>::max();
  bool step_aside_first = false;  // PlannerOptions::step_aside_first
};

class Lacam {
 public:
  Lacam(const Instance& instance, SuccessorCache& successors, std::uint64_t seed,
        double duplicate_cell, LacamOptions options = {});

  // Configurations from the starts to one where every agent is within r_t of its goal, or nothing
  // when the deadline passes first (or the reachable space is exhausted).
  // It also gives up at `stalled` when no configuration beyond the starts has been found by then.
  std::optional<std::vector<std::vector<Vec3>>> solve(
      Clock::time_point deadline, Clock::time_point stalled = Clock::time_point::max());
  // The last solve() gave up at its stall deadline.
  bool stalled() const { return stalled_; }
  // After solve() failed: the configurations from the starts to the most promising one reached
  // (deepest up to the look-ahead, then closest to the goals). Every step is collision-free, so a
  // robot can follow this prefix while the next replan runs. Only the start when nothing else.
  // With limited dynamics it ends with the robots braking to rest.
  std::vector<std::vector<Vec3>> best_prefix() const;
  const LacamStats& stats() const { return stats_; }

 private:
  // The configuration a step before the node's (from the agents' start velocities at the root).
  const std::vector<Vec3>& previous_of(const HNode& node) const {
    return node.parent ? node.parent->config : root_previous_;
  }
  const std::vector<Candidate>& candidates(const HNode& node, int agent) {
    return successors_.successors(agent, previous_of(node)[agent], node.config[agent]);
  }
  // With limited dynamics the key holds the step before too: arriving fast is another state.
  ConfigKey key_of(const std::vector<Vec3>& config, const std::vector<Vec3>& previous,
                   int depth) const;
  bool all_stoppable(const HNode& node) const;
  // With limited dynamics, appends every robot braking to rest; false when that runs into a
  // moving obstacle.
  bool append_braking(std::vector<std::vector<Vec3>>& configs) const;
  // Slow enough everywhere to stop, and the curves into that rest keep the agents apart.
  bool can_rest(const HNode& node) const;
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
  void consider_for_prefix(const HNode& node);
  int step_cost(const std::vector<Vec3>& from, const std::vector<Vec3>& to) const;
  int cost_lower_bound(const std::vector<Vec3>& config) const;
  double estimated_cost_to_go(const std::vector<Vec3>& config);
  // PIBT from the node, then (Monte-Carlo) more perturbed runs keeping the most promising.
  bool generate_successor(const HNode& node, const Pibt::CandidateSource& source,
                          const std::vector<Pibt::Constraint>& constraints,
                          Clock::time_point deadline, std::vector<Vec3>& next);
  // Steps from the root until a moving obstacle reaches an agent resting at the node's end.
  int clear_until(const HNode& node) const;
  // Some agent has no step (its candidates, escapes, staying) clear of the moving obstacles: no
  // constraint can help, so the node's search tree is not worth exploring.
  bool has_trapped_agent(const HNode& node);
  bool resting_clear(const HNode& node) const;
  // After a failed successor: the node at the top of `open` moves to its bottom.
  void set_aside(std::vector<HNode*>& open);

  const Instance& instance_;
  SuccessorCache& successors_;
  std::vector<Vec3> root_previous_;
  std::mt19937_64 rng_;
  LacamOptions options_;
  std::mt19937_64 perturbation_rng_;
  std::vector<Vec3> sample_;  // scratch for Monte-Carlo samples
  double duplicate_cell_;
  int agents_;
  MovingObstacles moving_;
  Pibt pibt_;
  static constexpr std::size_t kMaxLowLevelNodes = 4'000'000;  // about 160 MB
  std::vector<std::unique_ptr<HNode>> nodes_;
  LNodeArena low_nodes_;
  std::unordered_map<ConfigKey, HNode*, ConfigKeyHash> explored_;
  LacamStats stats_;
  // Prefixes deeper than this count as equally deep (then the distance to go decides).
  int prefix_depth_cap_;
  const HNode* best_prefix_ = nullptr;
  double best_prefix_remaining_ = 0;
  bool best_prefix_safe_ = false;
  int best_prefix_clear_ = 0;  // its clear_until
  bool stalled_ = false;
};

}  // namespace lf::planner
