// The committed prefix (MPC): the robots fly the current plan while the next one is solved, so
// the next one starts where they will be on it when it can take over, at the first of its
// waypoints due after the deadline, and the dispatched plan joins the two with continuous
// velocity.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "planner/instance.hpp"
#include "server/fleet_plan.hpp"

namespace lf::server {

// A robot farther than this from where the current plan has it is not committed to the plan: it
// is planned from where it is, braking to a stop until the takeover.
inline constexpr double kCommitTolerance = 0.15;  // m

struct Commitment {
  TimeMs t0_ms = 0;                      // when the current plan's step `from` was due
  std::size_t from = 0;                  // the step the robots are on now
  std::size_t until = 0;                 // the step the new plan starts at (due after the deadline)
  std::vector<planner::Path> flown;      // each robot's waypoints from..until
  std::vector<planner::Path> remainder;  // each robot's waypoints from until on
  std::vector<planner::Vec3> from_velocity;   // each robot's velocity into step `from`
  std::vector<planner::Vec3> until_velocity;  // and into step `until`, where the new plan starts
};

// The commitment to `current` for a new plan that takes over at `takeover_ms`; none when the plan
// does not cover the snapshot's robots or has not begun. `base` gives the acceleration limit.
std::optional<Commitment> commit_to(const FleetPlan& current, const planner::Instance& base,
                                    const PlanningSnapshot& snapshot, TimeMs takeover_ms);

// When the new plan takes over: at the committed step `until`.
TimeMs takeover_time(const Commitment& commitment, double step_duration);

// The new plan's paths behind the committed steps: waypoint k of the dispatched plan stays due at
// t0 + k dt, and it starts at the committed velocities.
void join_after(const Commitment& commitment, FleetPlan& plan);

}  // namespace lf::server
