// The reported metrics of a closed-loop run and the check against the loop's targets. Pure
// functions of the LoopRun, so every number in the tables can be recomputed from the JSON.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/loop_run.hpp"

namespace lf::bench {

struct LoopSummary {
  std::string label;  // run_label of its configuration
  std::string mode;
  std::string executor;  // kinematic or filtered
  int robots = 0;
  double rate_hz = 0;
  double period_ms = 0;
  double limit_ms = 0;  // PlannerOptions::time_limit (whole milliseconds)
  int pedestrians = 0;
  int cycles = 0;
  int solved = 0;
  int shrunk_obstacles = 0;  // replans that shrank a pedestrian to fit a robot
  int partial = 0;  // timed out with a collision-free prefix: the robots followed the prefix
  int failed = 0;   // timeout or invalid status: the robots kept the previous plan
  int invalid = 0;  // solved but rejected by validate_solution: a planner bug
  int deadline_misses = 0;
  double miss_percent = 0;
  std::optional<double> replan_p50_ms, replan_p99_ms, replan_max_ms;
  std::optional<double> overrun_p50_ms, overrun_p99_ms, overrun_max_ms;  // replan - limit
  double reuse_percent = 0;  // of all replans: ReplanResult::reused
  int repaired_robots = 0;   // start repairs, summed over replans
  int replans_with_repair = 0;
  sim::MonitorSummary collisions;
  int goals_reached = 0;
  double simulated_minutes = 0;
  double goals_per_minute = 0;
  int max_goal_wait = 0;
  int starved_robots = 0;
  double max_start_shift = 0;
  FilterActivity filter_activity;  // the filtered executor's
  std::string setup_error;
};

LoopSummary summarize_loop_run(const LoopRun& run);

// The loop's targets, for full-mode runs of a target configuration.
struct LoopTarget {
  int robots = 0;
  double rate_hz = 0;
  int cycles = 2000;
  double min_within_deadline_percent = 99;
};

std::vector<LoopTarget> loop_targets();
// The target the summary's configuration is measured against, if any (full mode only).
std::optional<LoopTarget> target_for(const LoopSummary& summary);
// What the run falls short of, one phrase each ("3 collisions"); empty when it meets them all.
// With the filtered executor people walk into robots that stopped for them, so its collision
// targets are issue 26's: no robot-robot or robot-obstacle collision and no contact at fault.
std::vector<std::string> target_shortfalls(const LoopSummary& summary, const LoopTarget& target);

}  // namespace lf::bench
