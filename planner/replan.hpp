// The replan API for the feedback loop: plan from the robots' latest positions, repairing them if
// tracking error made them infeasible, reusing the previous plan when the robots are still on it,
// and refining until the deadline. LF's section "Feedback Loop Integration".
#pragma once

#include <chrono>
#include <vector>

#include "planner/clearance_deficit.hpp"
#include "planner/goal_refuge.hpp"
#include "planner/planner.hpp"
#include "planner/start_repair.hpp"

namespace lf::planner {

struct ReplanRequest {
  // Starts are the robots' current positions; goals the current goals (any may have changed).
  Instance instance;
  // The last plan, one path per agent in the same order, or empty.
  std::vector<Path> previous;
  // seed, time limit (the deadline is the call plus this), roadmap; anytime refines to the end;
  // on a timeout the best collision-free prefix comes back as PlanStatus::partial.
  PlannerOptions options{.anytime = true, .partial_on_timeout = true};
  // Reuse the previous plan from its step k when every robot is within this of Q^k (metres).
  double reuse_threshold = 0.05;
  // The search stops this long before the time limit, so that freeing what it built still ends
  // by the deadline (how long that takes: docs/planner.md).
  std::chrono::microseconds teardown_reserve{1000};
  // Repair moves no robot farther than this (metres).
  double max_repair = 0.25;
  // A moving obstacle that came closer to a robot than its clearance is cut down to fit, and the
  // cut recovers at this fraction of the robots' top speed (d per step).
  double deficit_recovery_fraction = 0.2;
  // A robot inside (or at) that clearance may give up this much more to step aside rather than
  // flee along the obstacle's line (metres; clearance_deficit.hpp), unless its cut would then
  // exceed deficit_dip_max_cut.
  double deficit_dip = 0.05;
  double deficit_dip_max_cut = 0.1;
  // With hedges among the moving obstacles (MovingObstacle::hedge): the share of the time limit in
  // which a search keeping clear of them must find a solution. If it does not, the rest of the
  // time plans without them: a plan for the likely motion beats a robot left on a prefix that
  // stops in the unlikely one's way. 0 or 1: hedges are kept like any moving obstacle.
  double hedge_share = 0.5;
  RefugeSettings refuge;  // where robots wait when a moving obstacle will pass over their goals
};

struct ReplanResult {
  PlanResult plan;                    // status, paths (from the possibly repaired or reused starts)
  std::vector<Displacement> repairs;  // robots moved to make the start feasible
  // Holding agents' goals moved from the request's: to a repaired start, or out of other goals'
  // way (hold_points.hpp).
  std::vector<Displacement> held;
  bool reused = false;         // the previous plan seeded this one
  int reused_from_step = -1;   // its step k
  double reuse_deviation = 0;  // max over robots of |Q^k - position|
  std::vector<int> replanned;  // with reuse: agents whose paths were made anew
  // Moving obstacles that had come closer to a robot than its clearance, and were shrunk to fit.
  std::vector<ShrunkObstacle> shrunk_obstacles;
  // The moving obstacles the plan keeps clear of: the request's, with those shrinks applied.
  std::vector<MovingObstacle> moving_obstacles;
  // Goals a moving obstacle will pass over: this plan ends at the refuge instead.
  std::vector<GoalRefuge> refuges;
  // No plan kept clear of the hedges in time: this one was made without them.
  bool hedges_dropped = false;
  // Each robot's velocity where its path starts (the request's, or with reuse the kept plan's
  // into its step k): what the acceleration bound is judged from.
  std::vector<Vec3> start_velocities;
};

// The problem a replan's paths solve (what a validator must judge them against): the request's,
// from the paths' first points (repaired or reused starts), with its shrinks and refuges.
Instance planned_instance(const ReplanRequest& request, const ReplanResult& result);

ReplanResult replan(const ReplanRequest& request);

}  // namespace lf::planner
