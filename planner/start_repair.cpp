#include "planner/start_repair.hpp"

#include <random>
#include <sstream>

#include "planner/moving_obstacles.hpp"

namespace lf::planner {

namespace {

constexpr double kSeparationSlack = 1e-6;  // repaired agents clear 2r by this much
constexpr int kDirectionsPerRing = 24;
constexpr int kPasses = 8;

bool apart_from_others(const Instance& instance, const AgentClasses& classes, int agent,
                       const Vec3& p) {
  for (int other = 0; other < static_cast<int>(instance.agents.size()); ++other) {
    if (other != agent && !world::bodies_apart(classes.body(agent), p, classes.body(other),
                                               instance.agents[other].start, kSeparationSlack))
      return false;
  }
  return true;
}

bool feasible_start(const Instance& instance, const AgentClasses& classes,
                    const MovingObstacles& moving, int agent) {
  const Vec3& p = instance.agents[agent].start;
  return classes.field(agent).position_valid(p) && moving.position_clear(agent, p) &&
         apart_from_others(instance, classes, agent, p);
}

Vec3 random_direction(std::mt19937_64& rng, bool planar) {
  std::normal_distribution<double> gaussian;
  for (;;) {
    Vec3 v(gaussian(rng), gaussian(rng), planar ? 0.0 : gaussian(rng));
    if (v.norm() > 1e-9) return v.normalized();
  }
}

// The smallest seeded displacement from `origin` (rings of growing radius) to a start with room.
std::optional<Vec3> nearest_room(const Instance& instance, const AgentClasses& classes,
                                 const MovingObstacles& moving, int agent, const Vec3& origin,
                                 double max_displacement, std::mt19937_64& rng) {
  const ClearanceField& field = classes.field(agent);
  for (double radius = std::min(0.005, max_displacement);;
       radius = std::min(radius * 1.5, max_displacement)) {
    for (int k = 0; k < kDirectionsPerRing; ++k) {
      const Vec3 q =
          field.clamp_to_workspace(origin + radius * random_direction(rng, field.planar()));
      if ((q - origin).norm() > max_displacement) continue;
      if (field.position_roomy(q) && moving.position_clear(agent, q) &&
          apart_from_others(instance, classes, agent, q))
        return q;
    }
    if (radius >= max_displacement) break;
  }
  return std::nullopt;
}

}  // namespace

RepairOutcome repair_starts(Instance& instance, const AgentClasses& classes,
                            double max_displacement, std::uint64_t seed) {
  RepairOutcome outcome;
  std::mt19937_64 rng(seed);
  const MovingObstacles moving(instance);
  const int n = static_cast<int>(instance.agents.size());
  std::vector<Vec3> original;
  for (int i = 0; i < n; ++i) {
    AgentTask& agent = instance.agents[i];
    original.push_back(agent.start);
    // A robot outside the workspace (blown or drifted out) plans from the nearest point inside.
    agent.start = classes.field(i).clamp_to_workspace(agent.start);
  }
  for (int pass = 0; pass < kPasses; ++pass) {
    bool all_feasible = true;
    for (int agent = 0; agent < n; ++agent) {
      if (feasible_start(instance, classes, moving, agent)) continue;
      all_feasible = false;
      auto room = nearest_room(instance, classes, moving, agent,
                               classes.field(agent).clamp_to_workspace(original[agent]),
                               max_displacement, rng);
      if (!room) {
        std::ostringstream message;
        message << "agent " << instance.agents[agent].id << ": no feasible start within "
                << max_displacement << " m of its position (obstacle clearance or other robots)";
        outcome.message = message.str();
        return outcome;
      }
      instance.agents[agent].start = *room;
    }
    if (all_feasible) break;
  }
  for (int agent = 0; agent < n; ++agent) {
    if (!feasible_start(instance, classes, moving, agent)) {
      outcome.message = "agent " + instance.agents[agent].id + ": start could not be repaired";
      return outcome;
    }
    if (instance.agents[agent].start != original[agent]) {
      outcome.moved.push_back({agent, original[agent], instance.agents[agent].start});
    }
  }
  outcome.feasible = true;
  return outcome;
}

}  // namespace lf::planner
