#include "planner/space_time_search.hpp"

#include <cmath>
#include <queue>
#include <unordered_set>

namespace lf::planner {

namespace {

struct Node {
  Vec3 position;
  int step;
  int parent;
};

struct Entry {
  double priority;  // steps so far plus the estimated steps to go
  int step;
  int node;
  bool operator>(const Entry& other) const {
    if (priority != other.priority) return priority > other.priority;
    return step < other.step;  // deeper first among equals: reaches goals sooner
  }
};

// Positions rounded to cells, with the step (and, with limited dynamics, the cell of the step's
// change of position): the key of a visited state.
struct StateKey {
  std::int64_t x, y, z;
  std::int64_t vx, vy, vz;
  int step;
  bool operator==(const StateKey&) const = default;
};

struct StateKeyHash {
  std::size_t operator()(const StateKey& key) const {
    std::size_t hash = static_cast<std::size_t>(key.step) * 0x9e3779b97f4a7c15ull;
    for (std::int64_t v : {key.x, key.y, key.z, key.vx, key.vy, key.vz})
      hash = (hash ^ static_cast<std::size_t>(v)) * 0x100000001b3ull;
    return hash;
  }
};

Path trace(const std::vector<Node>& nodes, int last) {
  Path path;
  for (int n = last; n >= 0; n = nodes[n].parent) path.push_back(nodes[n].position);
  return Path(path.rbegin(), path.rend());
}

}  // namespace

std::optional<Path> find_space_time_path(int agent, const Vec3& before_start, const Vec3& start,
                                         const Instance& instance, SuccessorCache& successors,
                                         TrajectoryTable& others, const SpaceTimeLimits& limits) {
  const Vec3& goal = instance.agents[agent].goal;
  const double step_length = instance.step_of(agent);
  const double cell = std::min(step_length, instance.target_radius) / 2;
  // From a distance estimate (a candidate carries its own: no successors computed for it yet).
  auto steps_to_go = [&](double estimate) {
    const double remaining = estimate - instance.target_radius;
    return remaining > 0 ? std::ceil(remaining / step_length) : 0.0;
  };
  const StepDynamics& dynamics = successors.dynamics(agent);
  auto key_of = [&](const Vec3& previous, const Vec3& p, int step) {
    const Vec3 v = successors.limited() ? Vec3(p - previous) : Vec3::Zero();
    return StateKey{std::llround(p.x() / cell),
                    std::llround(p.y() / cell),
                    std::llround(p.z() / cell),
                    std::llround(v.x() / cell),
                    std::llround(v.y() / cell),
                    std::llround(v.z() / cell),
                    step};
  };
  std::vector<Node> nodes{{start, 0, -1}};
  auto previous_of = [&](const Node& node) -> const Vec3& {
    return node.parent < 0 ? before_start : nodes[node.parent].position;
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::unordered_set<StateKey, StateKeyHash> visited{key_of(before_start, start, 0)};
  const double start_estimate = steps_to_go(successors.estimate(agent, start));
  if (std::isinf(start_estimate)) return std::nullopt;
  open.push({start_estimate, 0, 0});

  for (int expansions = 0; !open.empty() && expansions < limits.max_expansions; ++expansions) {
    if ((expansions & 31) == 0 && std::chrono::steady_clock::now() >= limits.deadline) break;
    const Entry top = open.top();
    open.pop();
    const Node node = nodes[top.node];
    const Vec3 previous = previous_of(node);
    if ((node.position - goal).norm() <= instance.target_radius &&
        dynamics.stoppable(previous, node.position) &&
        others.rest_free(agent, previous, node.position, node.step)) {
      return trace(nodes, top.node);
    }
    if (node.step >= limits.max_steps) continue;
    for (const Candidate& candidate : successors.successors(agent, previous, node.position)) {
      if (std::isinf(candidate.cost_to_go)) continue;
      const int step = node.step + 1;
      if (!visited.insert(key_of(node.position, candidate.position, step)).second) continue;
      if (!others.move_free(agent, previous, node.position, candidate.position, node.step))
        continue;
      nodes.push_back({candidate.position, step, top.node});
      open.push(
          {step + steps_to_go(candidate.cost_to_go), step, static_cast<int>(nodes.size()) - 1});
    }
  }
  return std::nullopt;
}

}  // namespace lf::planner
