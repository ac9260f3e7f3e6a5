#include "clients/missiond/goal_sampler.hpp"

#include <algorithm>

#include "planner/clearance_field.hpp"
#include "planner/cost_to_go.hpp"
#include "planner/roadmap.hpp"

namespace lf::missions {

// Connectivity through the planner's own roadmap (as PlanningContext builds it for roadmap
// spacing 0): a goal passes when the cost-to-go of the reference reaches a roadmap vertex in
// sight of it. Only the static world counts: the fleet's agents and moving obstacles are dropped.
struct GoalSampler::Reachability {
  Reachability(const planner::Instance& world, const Vec3& reference)
      : spacing(planner::default_roadmap_spacing(world)),
        field(world, planner::kNeighbourhoodSteps * spacing),
        roadmap(field, world.workspace, spacing),
        from_reference(roadmap, field, reference) {}

  bool connected(const Vec3& candidate) { return from_reference.reachable_from(candidate, field); }

  double spacing;
  planner::ClearanceField field;
  planner::Roadmap roadmap;
  planner::CostToGo from_reference;  // lazily settled, so its work is shared by all candidates
};

namespace {

planner::Instance static_world(planner::Instance fleet) {
  fleet.agents.clear();
  fleet.moving_obstacles.clear();
  return fleet;
}

}  // namespace

GoalSampler::GoalSampler(const planner::Instance& fleet, const Region& region, std::uint64_t seed,
                         SamplerOptions options)
    : region_(region),
      // Only "at least the clearance?" is asked, so the distance may saturate just above it.
      obstacles_(fleet, fleet.agent_radius + options.clearance_margin + 0.1),
      spacing_(2 * fleet.agent_radius + options.spacing_margin),
      clearance_(fleet.agent_radius + options.clearance_margin),
      min_travel_(options.min_travel < 0 ? 2 * fleet.agent_radius : options.min_travel),
      attempts_(std::max(1, options.attempts)),
      random_(seed) {
  if (options.reachable_from) {
    reachability_ = std::make_shared<Reachability>(static_world(fleet), *options.reachable_from);
  }
}

bool GoalSampler::goal_valid(const Vec3& p, const std::vector<Vec3>& occupied) const {
  if (!region_.contains(p)) return false;
  if (std::any_of(occupied.begin(), occupied.end(),
                  [&](const Vec3& q) { return (p - q).norm() < spacing_; }))
    return false;
  return obstacles_(p, clearance_) >= clearance_;
}

std::optional<Vec3> GoalSampler::sample(const std::optional<Vec3>& from,
                                        const std::vector<Vec3>& occupied) {
  for (int attempt = 0; attempt < attempts_; ++attempt) {
    const Vec3 p = draw();
    const bool too_near = from && attempt < attempts_ / 2 && (p - *from).norm() < min_travel_;
    if (!too_near && goal_valid(p, occupied) && reachable(p)) return p;
  }
  return std::nullopt;
}

bool GoalSampler::reachable(const Vec3& p) {
  if (!reachability_ || reachability_->connected(p)) return true;
  ++unreachable_candidates_;
  return false;
}

double GoalSampler::uniform(double low, double high) {
  if (!(high > low)) return low;
  const double unit = static_cast<double>(random_() >> 11) * 0x1.0p-53;  // [0, 1)
  return low + (high - low) * unit;
}

Vec3 GoalSampler::draw() {
  // Evaluated in x, y, z order on purpose: the sequence must not depend on argument order.
  const double x = uniform(region_.min.x(), region_.max.x());
  const double y = uniform(region_.min.y(), region_.max.y());
  const double z = uniform(region_.min.z(), region_.max.z());
  return {x, y, z};
}

}  // namespace lf::missions
