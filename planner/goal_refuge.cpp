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

  // The refuge for `agent`, whose goal is not clear to rest at, or none. One reached by a straight
  // move at full speed clear of the moving obstacles comes first: the nearest clear spot is often
  // in a person's wake, on the far side of their line, and getting there means crossing it.
  std::optional<Vec3> refuge(int agent) const {
    if (auto direct = refuge(agent, true)) return direct;
    return refuge(agent, false);
  }

 private:
  std::optional<Vec3> refuge(int agent, bool direct) const {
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
        if (!usable(agent, p) || (direct && !straight_move_clear(agent, p))) continue;
        best = p;
        best_distance = distance;
      }
      if (best) return best;
    }
    return std::nullopt;
  }

  // From the start to p in steps of d along the segment, each clear of the moving obstacles.
  bool straight_move_clear(int agent, const Vec3& p) const {
    const Vec3& start = instance_.agents[agent].start;
    const double length = (p - start).norm();
    const double d = instance_.travel_distance;
    if (!(d > 0)) return true;
    const int steps = static_cast<int>(std::ceil(length / d));
    Vec3 from = start;
    for (int step = 0; step < steps; ++step) {
      const Vec3 to = step + 1 == steps ? p : start + (p - start) * ((step + 1) * d / length);
      if (!moving_.move_clear(agent, from, to, step)) return false;
      from = to;
    }
    return true;
  }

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
