// The replan API for the feedback loop: plan from the robots' latest positions, repairing them if
// tracking error made them infeasible, reusing the previous plan when the robots are still on it,
// and refining until the deadline. LF's section "Feedback Loop Integration".
#pragma once

#include <vector>

#include "planner/planner.hpp"
#include "planner/start_repair.hpp"

namespace lf::planner {

struct ReplanRequest {
  // Starts are the robots' current positions; goals the current goals (any may have changed).
  Instance instance;
  // The last plan, one path per agent in the same order, or empty.
  std::vector<Path> previous;
  // seed, time limit (the deadline is the call plus this), roadmap; anytime refines to the end.
  PlannerOptions options{.anytime = true};
  // Reuse the previous plan from its step k when every robot is within this of Q^k (metres).
  double reuse_threshold = 0.05;
  // Repair moves no robot farther than this (metres).
  double max_repair = 0.25;
};

struct ReplanResult {
  PlanResult plan;                    // status, paths (from the possibly repaired or reused starts)
  std::vector<Displacement> repairs;  // robots moved to make the start feasible
  bool reused = false;                // the previous plan seeded this one
  int reused_from_step = -1;          // its step k
  double reuse_deviation = 0;         // max over robots of |Q^k - position|
  std::vector<int> replanned;         // with reuse: agents whose paths were made anew
};

ReplanResult replan(const ReplanRequest& request);

}  // namespace lf::planner
