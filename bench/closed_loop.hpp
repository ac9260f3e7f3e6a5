// The closed loop in simulated time: every cycle replans from the robots' executed positions
// (wall-clock deadline = one period), validates and dispatches the plan, and executes one step.
#pragma once

#include <vector>

#include "bench/loop_run.hpp"
#include "planner/instance.hpp"
#include "planner/replan.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

namespace lf::bench {

// Sees a run as it happens: the recorder of executed trajectories, the progress line.
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  // Before the first cycle: the arena with the robots' starts and first goals, tick = one period,
  // and the pedestrians (lf-sim's scripted walkers; at tick k they are where centre_at(k period)
  // puts them).
  virtual void started(const planner::Instance& /*arena*/,
                       const std::vector<sim::ScriptedObstacle>& /*pedestrians*/) {}
  // After each move (tick 0: the starts), with the robots that were just given a new goal.
  virtual void ticked(int /*tick*/, const std::vector<planner::Vec3>& /*positions*/,
                      const std::vector<sim::ScriptedObstacle>& /*pedestrians*/,
                      const std::vector<planner::Vec3>& /*goals*/,
                      const std::vector<int>& /*new_goals*/) {}
  // After each replan: what was asked, what came back, and whether it was dispatched.
  virtual void replanned(int /*cycle*/, const planner::ReplanRequest& /*request*/,
                         const planner::ReplanResult& /*result*/, const CycleSample& /*sample*/) {}
  // After each cycle, with the run so far.
  virtual void cycled(const LoopRun& /*run*/) {}
};

// Seeds: the arena depends on config.seed only (so runs of any n share the poles), everything
// else on (seed, n) and a stream name; the planner's seed also on the cycle.
LoopRun run_closed_loop(const LoopConfig& config, const std::vector<LoopObserver*>& observers = {});

}  // namespace lf::bench
