#include "bench/roadmap_reachability.hpp"

#include <memory>

#include "planner/clearance_field.hpp"
#include "planner/cost_to_go.hpp"
#include "planner/roadmap.hpp"

namespace lf::bench {
namespace {

// Connectivity through the planner's own roadmap: a point passes when the cost-to-go of the
// reference reaches a roadmap vertex in sight of it.
struct Reachability {
  Reachability(const planner::Instance& world, const planner::Vec3& reference)
      : spacing(planner::default_roadmap_spacing(world)),
        field(world, planner::kNeighbourhoodSteps * spacing),
        roadmap(field, world.workspace, spacing),
        from_reference(roadmap, field, reference) {}

  bool connected(const planner::Vec3& candidate) {
    return from_reference.reachable_from(candidate, field);
  }

  double spacing;
  planner::ClearanceField field;
  planner::Roadmap roadmap;
  planner::CostToGo from_reference;  // lazily settled, so its work is shared by all candidates
};

planner::Instance static_world(planner::Instance fleet) {
  fleet.agents.clear();
  fleet.moving_obstacles.clear();
  return fleet;
}

}  // namespace

std::function<bool(const planner::Vec3&)> roadmap_reachable_from(const planner::Instance& world,
                                                                 const planner::Vec3& reference) {
  auto reachability = std::make_shared<Reachability>(static_world(world), reference);
  return [reachability](const planner::Vec3& p) { return reachability->connected(p); };
}

}  // namespace lf::bench
