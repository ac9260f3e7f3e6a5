#include "bench/goal_sampler.hpp"

#include "planner/clearance_field.hpp"
#include "planner/cost_to_go.hpp"
#include "planner/roadmap.hpp"

namespace lf::bench {

using planner::Vec3;

// Connectivity through the planner's own roadmap (as PlanningContext builds it for roadmap
// spacing 0): a goal passes when the cost-to-go of the reference reaches a roadmap vertex in
// sight of it, which is the test plan() applies between a start and its goal. The generator's
// independent main-region test is private to instance_generator.cpp.
struct GoalSampler::Reachability {
  Reachability(const planner::Instance& arena, const Vec3& reference)
      : spacing(planner::default_roadmap_spacing(arena)),
        field(arena, planner::kNeighbourhoodSteps * spacing),
        roadmap(field, arena.workspace, spacing),
        from_reference(roadmap, field, reference) {}

  bool connected(const Vec3& candidate) { return from_reference.reachable_from(candidate, field); }

  double spacing;
  planner::ClearanceField field;
  planner::Roadmap roadmap;
  planner::CostToGo from_reference;  // lazily settled, so its work is shared by all candidates
};

namespace {

// The arena without agents or moving obstacles: only what the goals must keep clear of.
planner::Instance static_arena(planner::Instance arena) {
  arena.agents.clear();
  arena.moving_obstacles.clear();
  return arena;
}

}  // namespace

GoalSampler::GoalSampler(const planner::Instance& arena, const Vec3& reference,
                         const GoalRules& rules, std::uint64_t seed)
    : arena_(static_arena(arena)),
      rules_(rules),
      geometry_(arena_),
      reachability_(std::make_unique<Reachability>(arena_, reference)),
      rng_(seed) {}

GoalSampler::~GoalSampler() = default;

std::optional<Vec3> GoalSampler::sample(const std::vector<Vec3>& goals, std::size_t robot) {
  for (int attempt = 0; attempt < rules_.max_tries; ++attempt) {
    const Vec3 candidate = uniform_candidate();
    if (!geometry_.point_clear(candidate, arena_.agent_radius + rules_.obstacle_margin)) continue;
    if (!apart_from_other_goals(candidate, goals, robot)) continue;
    if (!reachability_->connected(candidate)) {
      ++unreachable_candidates_;
      continue;
    }
    return candidate;
  }
  return std::nullopt;
}

// Uniform over the centres whose sphere lies inside the workspace (x, y only when planar).
Vec3 GoalSampler::uniform_candidate() {
  const planner::Workspace& workspace = arena_.workspace;
  const bool planar = workspace.planar();
  Vec3 point;
  for (int axis = 0; axis < 3; ++axis) {
    const double inset = planar && axis == 2 ? 0 : arena_.agent_radius;
    const double lo = workspace.min[axis] + inset, hi = workspace.max[axis] - inset;
    point[axis] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng_) : lo;
  }
  return point;
}

bool GoalSampler::apart_from_other_goals(const Vec3& candidate, const std::vector<Vec3>& goals,
                                         std::size_t robot) const {
  const double separation = 2 * arena_.agent_radius + rules_.goal_margin;
  for (std::size_t other = 0; other < goals.size(); ++other)
    if (other != robot && (goals[other] - candidate).norm() < separation) return false;
  return true;
}

}  // namespace lf::bench
