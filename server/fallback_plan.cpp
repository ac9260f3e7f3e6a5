#include "server/fallback_plan.hpp"

#include <cmath>

#include "planner/metrics.hpp"
#include "planner/validator/validator.hpp"
#include "server/hold_plan.hpp"

namespace lf::server {

using planner::Path;

std::vector<Path> remainder_of(const FleetPlan& current, const PlanningSnapshot& snapshot) {
  if (!covers(current, snapshot)) return {};
  const std::size_t k = step_at(current, snapshot.taken_ms);
  std::vector<Path> remainder;
  for (const Path& path : current.paths) remainder.push_back(suffix_from(path, k));
  return remainder;
}

namespace {

// The rest of `current` as a plan of its own, if it is still clear against the obstacles now.
FleetPlan kept_if_clear(const FleetPlan& current, const planner::Instance& base,
                        const planner::Instance& instance, const PlanningSnapshot& snapshot,
                        const planner::ReplanResult& result) {
  const std::vector<Path> remainder = remainder_of(current, snapshot);
  if (remainder.empty()) return {};
  FleetPlan plan;
  planner::Instance kept = instance;
  const std::size_t k = step_at(current, snapshot.taken_ms);
  for (std::size_t i = 0; i < kept.agents.size() && i < current.paths.size(); ++i) {
    kept.agents[i].velocity = velocity_into(current, i, k);
    plan.start_velocities.push_back(kept.agents[i].velocity);
  }
  kept.moving_obstacles =
      result.moving_obstacles.empty() ? instance.moving_obstacles : result.moving_obstacles;
  for (std::size_t i = 0; i < kept.agents.size(); ++i) kept.agents[i].start = remainder[i].front();
  const auto padded = planner::padded_to_common_length(remainder);
  if (!planner::validate_solution(kept, padded, planner::SolutionScope::prefix).ok()) return {};
  plan.paths = padded;
  plan.origin = "kept";
  plan.t0_ms = current.t0_ms +
               static_cast<TimeMs>(std::llround(static_cast<double>(k) * current.dt * 1000.0));
  plan.dt = base.step_duration;
  for (const auto& robot : snapshot.robots) plan.robots.push_back(robot.id);
  return plan;
}

}  // namespace

FleetPlan fallback_plan(const FleetPlan& current, const planner::Instance& base,
                        const planner::Instance& instance, const PlanningSnapshot& snapshot,
                        const planner::ReplanResult& result) {
  FleetPlan plan = kept_if_clear(current, base, instance, snapshot, result);
  if (plan.paths.empty()) plan = hold_plan(base, snapshot, false);
  plan.status = result.plan.status;
  plan.message = result.plan.message;
  return plan;
}

}  // namespace lf::server
