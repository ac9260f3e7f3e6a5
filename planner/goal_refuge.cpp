#include "planner/goal_refuge.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "planner/moving_obstacles.hpp"

namespace lf::planner {

namespace {

constexpr int kRings = 20;       // of spacing d/2: out to 10 d from the goal
constexpr int kRingPoints = 16;  // per ring, evenly spaced in the horizontal plane

// The earliest step at which an agent moving d per step from `start` can be at `p`.
int earliest_step(const Vec3& start, const Vec3& p, double d) {
  return d > 0 ? static_cast<int>(std::floor((p - start).norm() / d)) : 0;
}

class RefugeSearch {
 public:
  RefugeSearch(const Instance& instance, const ClearanceField& field)
      : instance_(instance), field_(field), moving_(instance) {}

  bool empty() const { return moving_.empty() || moving_.horizon_steps() == 0; }

  bool clear_to_rest(int agent, const Vec3& p) const {
    const int from = earliest_step(instance_.agents[agent].start, p, instance_.travel_distance);
    return moving_.rest_clear(agent, p, from);
  }

  // The refuge for `agent`, whose goal is not clear to rest at, or none.
  std::optional<Vec3> refuge(int agent) const {
    const AgentTask& task = instance_.agents[agent];
    const double spacing = instance_.travel_distance / 2;
    for (int ring = 1; ring <= kRings; ++ring) {
      std::optional<Vec3> best;
      double best_distance = 0;
      for (int k = 0; k < kRingPoints; ++k) {
        const double angle = 2 * std::numbers::pi * k / kRingPoints;
        const Vec3 p = task.goal + ring * spacing * Vec3(std::cos(angle), std::sin(angle), 0);
        const double distance = (p - task.start).norm();
        if (best && distance >= best_distance) continue;
        if (!usable(agent, p)) continue;
        best = p;
        best_distance = distance;
      }
      if (best) return best;
    }
    return std::nullopt;
  }

 private:
  bool usable(int agent, const Vec3& p) const {
    // In sight of the goal, and clear of static obstacles by the margin of any stop.
    if (!field_.motion_valid(instance_.agents[agent].goal, p)) return false;
    const double separation = 2 * instance_.agent_radius + 1e-3;
    for (std::size_t j = 0; j < instance_.agents.size(); ++j) {
      if (static_cast<int>(j) != agent && (instance_.agents[j].goal - p).norm() < separation)
        return false;
    }
    return clear_to_rest(agent, p);
  }

  const Instance& instance_;
  const ClearanceField& field_;
  MovingObstacles moving_;
};

}  // namespace

std::vector<GoalRefuge> move_goals_out_of_the_way(Instance& instance, const ClearanceField& field,
                                                  std::chrono::steady_clock::time_point deadline) {
  std::vector<GoalRefuge> moved;
  const RefugeSearch search(instance, field);  // reads instance's goals as they are replaced
  if (search.empty()) return moved;
  for (int i = 0; i < static_cast<int>(instance.agents.size()); ++i) {
    if (std::chrono::steady_clock::now() >= deadline) break;
    AgentTask& agent = instance.agents[i];
    if (search.clear_to_rest(i, agent.goal)) continue;
    const std::optional<Vec3> refuge = search.refuge(i);
    if (!refuge) continue;
    moved.push_back({agent.id, agent.goal, *refuge});
    agent.goal = *refuge;
  }
  return moved;
}

void set_goals(Instance& instance, const std::vector<GoalRefuge>& refuges,
               Vec3 GoalRefuge::*target) {
  for (const GoalRefuge& refuge : refuges) {
    for (AgentTask& agent : instance.agents) {
      if (agent.id == refuge.agent) agent.goal = refuge.*target;
    }
  }
}

}  // namespace lf::planner
