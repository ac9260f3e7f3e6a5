// A high-level search node of LaCAM: one configuration, its PIBT priorities, and the queue of
// low-level constraint nodes still to try from it. Okumura, "LaCAM", AAAI 2023.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "planner/lnode.hpp"

namespace lf::planner {

// Positions rounded to a cell of a given size: configurations whose agents share cells count as
// duplicates, since continuous configurations never repeat exactly.
struct ConfigKey {
  std::vector<std::int32_t> cells;
  std::size_t hash = 0;
  bool operator==(const ConfigKey& other) const { return cells == other.cells; }
};

struct ConfigKeyHash {
  std::size_t operator()(const ConfigKey& key) const { return key.hash; }
};

// `step` joins the key where time matters (moving obstacles): waiting for one to pass would
// otherwise count as a duplicate of the configuration before.
ConfigKey make_config_key(const std::vector<Vec3>& config, double cell_size, int step = 0);

struct HNode {
  std::vector<Vec3> config;
  const HNode* parent = nullptr;
  int depth = 0;                   // steps from the root
  int cost = 0;                    // agent-steps so far, not counting agents resting at their goals
  std::vector<double> priorities;  // PIBT's: grows while an agent is away from its goal
  std::vector<int> order;          // agents by decreasing priority
  std::deque<std::int32_t> search_tree;  // low-level nodes (arena indices), breadth first
  bool checked_for_traps = false;        // after its first failed generation
};

}  // namespace lf::planner
