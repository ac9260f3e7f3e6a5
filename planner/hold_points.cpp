#include "planner/hold_points.hpp"

#include <optional>

#include "planner/ring_search.hpp"

namespace lf::planner {

namespace {

constexpr double kSeparationSlack = 1e-6;

class HoldPlacement {
 public:
  HoldPlacement(const Instance& instance, const AgentClasses& classes)
      : instance_(instance), classes_(classes) {
    for (std::size_t i = 0; i < instance.agents.size(); ++i)
      if (!instance.agents[i].hold) take(i);
  }

  // Where agent i holds: its own hold point when that fits, else the nearest one that does.
  std::optional<Vec3> place(std::size_t i) const {
    const AgentTask& agent = instance_.agents[i];
    const ClearanceField& field = classes_.field(i);
    if (field.position_valid(agent.goal) && apart(i, agent.goal)) return agent.goal;
    // Sight is judged from a valid hold point only: from inside an obstacle's clearance no motion
    // is valid, and the nearest way out is what is wanted.
    const bool from_valid = field.position_valid(agent.goal);
    const RingSearch rings{.spacing = instance_.step_of(i) / 2};  // out to 10 d_i
    // Roomy rather than merely valid: a point grazing an obstacle would trap the robot.
    return nearest_on_rings(agent.goal, agent.start, rings, [&](const Vec3& p) {
      return field.position_roomy(p) && apart(i, p) &&
             (!from_valid || field.motion_valid(agent.goal, p));
    });
  }

  void take(std::size_t i) { taken_.push_back(i); }

 private:
  bool apart(std::size_t i, const Vec3& p) const {
    for (std::size_t other : taken_)
      if (!world::bodies_apart(classes_.body(i), p, classes_.body(other),
                               instance_.agents[other].goal, kSeparationSlack))
        return false;
    return true;
  }

  const Instance& instance_;
  const AgentClasses& classes_;
  std::vector<std::size_t> taken_;  // agents whose goals stay where they are
};

}  // namespace

std::vector<Displacement> place_hold_points(Instance& instance, const AgentClasses& classes) {
  HoldPlacement placement(instance, classes);
  std::vector<Displacement> moved;
  for (int i = 0; i < static_cast<int>(instance.agents.size()); ++i) {
    AgentTask& agent = instance.agents[i];
    if (!agent.hold) continue;
    const std::optional<Vec3> placed = placement.place(i);
    if (placed && *placed != agent.goal) {
      moved.push_back({i, agent.goal, *placed});
      agent.goal = *placed;
    }
    placement.take(i);
  }
  return moved;
}

}  // namespace lf::planner
