#include "planner/goal_refuge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "planner/moving_obstacles.hpp"
#include "planner/ring_search.hpp"

namespace lf::planner {

namespace {

// The earliest step at which an agent moving d per step from `start` can be at `p`.
int earliest_step(const Vec3& start, const Vec3& p, double d) {
  return d > 0 ? static_cast<int>(std::floor((p - start).norm() / d)) : 0;
}

class RefugeSearch {
 public:
  RefugeSearch(const Instance& instance, const AgentClasses& classes,
               const RefugeSettings& settings)
      : instance_(instance), classes_(classes), moving_(instance) {
    if (!settings.walk_back_from_sides) return;
    std::vector<MovingObstacle> ways_back = walking_back_from_sides(instance.moving_obstacles);
    if (ways_back.empty()) return;
    Instance waiting = instance;
    for (MovingObstacle& back : ways_back) waiting.moving_obstacles.push_back(std::move(back));
    waiting_.emplace(waiting);
  }

  bool empty() const { return moving_.empty() || moving_.horizon_steps() == 0; }

  // Resting at p from the earliest step the agent could be there stays clear of the moving
  // obstacles (and of their ways back from the sides, when judged).
  bool clear_to_rest(int agent, const Vec3& p, bool ways_back) const {
    const MovingObstacles& judge = ways_back && waiting_ ? *waiting_ : moving_;
    return judge.rest_clear(agent, p, earliest(agent, p));
  }
  // The agent's goal is clear to rest at, ways back and all.
  bool goal_clear(int agent) const {
    return clear_to_rest(agent, instance_.agents[agent].goal, true);
  }

  // The refuge for `agent`, whose goal is not clear to rest at, or none. One clear of the ways
  // back comes first, then any; in each, one reached by a straight move at full speed clear of
  // the moving obstacles first: the nearest clear spot is often in a person's wake, on the far
  // side of their line, and getting there means crossing it.
  std::optional<Vec3> refuge(int agent) const {
    for (const bool ways_back : {true, false}) {
      if (ways_back && !waiting_) continue;
      for (const bool direct : {true, false})
        if (auto found = refuge(agent, direct, ways_back)) return found;
    }
    return std::nullopt;
  }

 private:
  int earliest(int agent, const Vec3& p) const {
    return earliest_step(instance_.agents[agent].start, p, instance_.step_of(agent));
  }

  std::optional<Vec3> refuge(int agent, bool direct, bool ways_back) const {
    const AgentTask& task = instance_.agents[agent];
    const RingSearch rings{.spacing = instance_.step_of(agent) / 2};  // out to 10 d_i
    return nearest_on_rings(task.goal, task.start, rings, [&](const Vec3& p) {
      return usable(agent, p, ways_back) && (!direct || straight_move_clear(agent, p));
    });
  }

  // From the start to p in steps of d along the segment, each clear of the moving obstacles.
  bool straight_move_clear(int agent, const Vec3& p) const {
    const Vec3& start = instance_.agents[agent].start;
    const double length = (p - start).norm();
    const double d = instance_.step_of(agent);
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

  bool usable(int agent, const Vec3& p, bool ways_back) const {
    // In sight of the goal, and clear of static obstacles by the margin of any stop.
    if (!classes_.field(agent).motion_valid(instance_.agents[agent].goal, p)) return false;
    for (std::size_t j = 0; j < instance_.agents.size(); ++j) {
      if (static_cast<int>(j) != agent &&
          !world::bodies_apart(classes_.body(agent), p, classes_.body(j), instance_.agents[j].goal,
                               1e-3))
        return false;
    }
    return clear_to_rest(agent, p, ways_back);
  }

  const Instance& instance_;
  const AgentClasses& classes_;
  MovingObstacles moving_;
  std::optional<MovingObstacles> waiting_;  // with the ways back, when judged and there are any
};

}  // namespace

std::vector<MovingObstacle> walking_back_from_sides(const std::vector<MovingObstacle>& moving) {
  std::vector<MovingObstacle> ways_back;
  for (const MovingObstacle& obstacle : moving) {
    if (obstacle.hedge || !std::isfinite(obstacle.stops_after) ||
        obstacle.velocity.squaredNorm() == 0)
      continue;
    MovingObstacle back = obstacle;
    back.id += " (walking back)";
    const Vec3 mirrored = 2 * std::max(0.0, obstacle.stops_after) * obstacle.velocity;
    if (auto* sphere = std::get_if<SphereObstacle>(&back.shape)) sphere->center += mirrored;
    if (auto* cylinder = std::get_if<CylinderObstacle>(&back.shape))
      cylinder->center += mirrored.head<2>();
    back.velocity = -obstacle.velocity;
    back.stops_after = std::numeric_limits<double>::infinity();
    ways_back.push_back(std::move(back));
  }
  return ways_back;
}

std::vector<GoalRefuge> move_goals_out_of_the_way(Instance& instance, const AgentClasses& classes,
                                                  const RefugeSettings& settings,
                                                  std::chrono::steady_clock::time_point deadline) {
  std::vector<GoalRefuge> moved;
  if (!settings.move_goals) return moved;
  // Reads instance's goals as they are replaced.
  const RefugeSearch search(instance, classes, settings);
  if (search.empty()) return moved;
  for (int i = 0; i < static_cast<int>(instance.agents.size()); ++i) {
    if (std::chrono::steady_clock::now() >= deadline) break;
    AgentTask& agent = instance.agents[i];
    if (search.goal_clear(i)) continue;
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
