#include "server/plan_commitment.hpp"

#include <algorithm>
#include <cmath>

#include "planner/step_dynamics.hpp"
#include "server/hold_plan.hpp"

namespace lf::server {

using planner::Path;
using planner::Vec3;

std::optional<Commitment> commit_to(const FleetPlan& current, const planner::Instance& base,
                                    const PlanningSnapshot& snapshot, TimeMs takeover_ms) {
  if (!covers(current, snapshot) || current.dt <= 0) return std::nullopt;
  const double dt_ms = current.dt * 1000.0;
  const double now_step = static_cast<double>(snapshot.taken_ms - current.t0_ms) / dt_ms;
  if (now_step < 0) return std::nullopt;
  Commitment commitment;
  commitment.from = static_cast<std::size_t>(std::floor(now_step));
  commitment.until =
      static_cast<std::size_t>(std::ceil(static_cast<double>(takeover_ms - current.t0_ms) / dt_ms));
  commitment.until = std::max(commitment.until, commitment.from + 1);
  commitment.t0_ms =
      current.t0_ms +
      static_cast<TimeMs>(std::llround(static_cast<double>(commitment.from) * dt_ms));
  const planner::StepDynamics dynamics = planner::StepDynamics::of(base);
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i) {
    const Path& path = current.paths[i];
    const Vec3& at = snapshot.robots[i].position;
    if ((position_on(path, now_step) - at).norm() <= kCommitTolerance) {
      commitment.flown.push_back(steps_between(path, commitment.from, commitment.until));
      commitment.remainder.push_back(suffix_from(path, commitment.until));
      commitment.from_velocity.push_back(velocity_into(current, i, commitment.from));
      commitment.until_velocity.push_back(velocity_into(current, i, commitment.until));
    } else {
      // Off its plan: planned from where it is, braking to a stop until the takeover. The others
      // keep theirs: restarting every robot's plan from its position now would move each
      // reference back by the replan's latency, and one robot dodging a person would unsettle the
      // fleet.
      const Vec3& velocity = snapshot.robots[i].velocity;
      Path braking =
          braking_path(dynamics, at, velocity, current.dt, commitment.until - commitment.from);
      const Vec3 last_step = (braking.back() - braking[braking.size() - 2]) / current.dt;
      commitment.remainder.push_back({braking.back()});
      commitment.flown.push_back(std::move(braking));
      commitment.from_velocity.push_back(dynamics.limited() ? velocity : Vec3::Zero());
      commitment.until_velocity.push_back(dynamics.limited() ? last_step : Vec3::Zero());
    }
  }
  return commitment;
}

TimeMs takeover_time(const Commitment& commitment, double step_duration) {
  return commitment.t0_ms +
         static_cast<TimeMs>(std::llround(static_cast<double>(commitment.until - commitment.from) *
                                          step_duration * 1000.0));
}

void join_after(const Commitment& commitment, FleetPlan& plan) {
  plan.start_velocities = commitment.from_velocity;
  for (std::size_t i = 0; i < plan.paths.size(); ++i) {
    Path flown = commitment.flown[i];
    flown.pop_back();  // the new path starts there (or at its repair)
    plan.paths[i].insert(plan.paths[i].begin(), flown.begin(), flown.end());
  }
  plan.t0_ms = commitment.t0_ms;
}

}  // namespace lf::server
