#include "planner/hold_points.hpp"

#include <optional>

#include "planner/ring_search.hpp"

namespace lf::planner {

namespace {

constexpr double kSeparationSlack = 1e-6;

class HoldPlacement {
 public:
  HoldPlacement(const Instance& instance, const ClearanceField& field)
      : instance_(instance), field_(field), separation_(2 * instance.agent_radius) {
    for (const AgentTask& agent : instance.agents)
      if (!agent.hold) taken_.push_back(agent.goal);
  }

  // Where `agent` holds: its own hold point when that fits, else the nearest one that does.
  std::optional<Vec3> place(const AgentTask& agent) const {
    if (fits(agent.goal)) return agent.goal;
    // Sight is judged from a valid hold point only: from inside an obstacle's clearance no motion
    // is valid, and the nearest way out is what is wanted.
    const bool from_valid = field_.position_valid(agent.goal);
    const RingSearch rings{.spacing = instance_.travel_distance / 2};  // out to 10 d
    // Roomy rather than merely valid: a point grazing an obstacle would trap the robot.
    return nearest_on_rings(agent.goal, agent.start, rings, [&](const Vec3& p) {
      return field_.position_roomy(p) && apart(p) &&
             (!from_valid || field_.motion_valid(agent.goal, p));
    });
  }

  void take(const Vec3& goal) { taken_.push_back(goal); }

 private:
  bool fits(const Vec3& p) const { return field_.position_valid(p) && apart(p); }

  bool apart(const Vec3& p) const {
    for (const Vec3& goal : taken_)
      if ((goal - p).norm() < separation_ + kSeparationSlack) return false;
    return true;
  }

  const Instance& instance_;
  const ClearanceField& field_;
  double separation_;
  std::vector<Vec3> taken_;  // goals that stay where they are
};

}  // namespace

std::vector<Displacement> place_hold_points(Instance& instance, const ClearanceField& field) {
  HoldPlacement placement(instance, field);
  std::vector<Displacement> moved;
  for (int i = 0; i < static_cast<int>(instance.agents.size()); ++i) {
    AgentTask& agent = instance.agents[i];
    if (!agent.hold) continue;
    const std::optional<Vec3> placed = placement.place(agent);
    if (placed && *placed != agent.goal) {
      moved.push_back({i, agent.goal, *placed});
      agent.goal = *placed;
    }
    placement.take(agent.goal);
  }
  return moved;
}

}  // namespace lf::planner
