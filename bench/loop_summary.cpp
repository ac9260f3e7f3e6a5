#include "bench/loop_summary.hpp"

#include <cmath>

#include "bench/bench_report.hpp"

namespace lf::bench {
namespace {

void summarize_cycles(const LoopRun& run, LoopSummary& summary) {
  std::vector<double> replan_ms, overrun_ms;
  int reused = 0;
  for (const CycleSample& cycle : run.cycles) {
    const bool solved = cycle.status == planner::PlanStatus::solved;
    const bool partial = cycle.status == planner::PlanStatus::partial;
    summary.solved += solved;
    summary.partial += partial;
    summary.failed += !solved && !partial;
    reused += cycle.reused;
    summary.deadline_misses += cycle.replan_ms > summary.period_ms + run.config.deadline_slack_ms;
    summary.repaired_robots += cycle.repaired;
    summary.shrunk_obstacles += cycle.shrunk_obstacles > 0;
    summary.replans_with_repair += cycle.repaired > 0;
    replan_ms.push_back(cycle.replan_ms);
    overrun_ms.push_back(cycle.replan_ms - cycle.limit_ms);
  }
  summary.cycles = static_cast<int>(run.cycles.size());
  summary.miss_percent = summary.cycles > 0 ? 100.0 * summary.deadline_misses / summary.cycles : 0;
  summary.reuse_percent = summary.cycles > 0 ? 100.0 * reused / summary.cycles : 0;
  summary.replan_p50_ms = percentile(replan_ms, 0.5);
  summary.replan_p99_ms = percentile(replan_ms, 0.99);
  summary.replan_max_ms = percentile(replan_ms, 1);
  summary.overrun_p50_ms = percentile(overrun_ms, 0.5);
  summary.overrun_p99_ms = percentile(overrun_ms, 0.99);
  summary.overrun_max_ms = percentile(std::move(overrun_ms), 1);
  if (!run.cycles.empty()) summary.limit_ms = run.cycles.front().limit_ms;
}

}  // namespace

LoopSummary summarize_loop_run(const LoopRun& run) {
  LoopSummary summary;
  summary.label = run_label(run.config);
  summary.mode = mode_name(run.config.mode);
  summary.executor = executor_name(run.config.executor);
  summary.robots = run.config.robots;
  summary.rate_hz = run.config.rate_hz;
  summary.period_ms = run.config.period_ms();
  summary.pedestrians = run.config.pedestrians;
  summary.setup_error = run.setup_error;
  summarize_cycles(run, summary);
  summary.invalid = static_cast<int>(run.invalid_plans.size());
  summary.collisions = run.collisions;
  summary.goals_reached = run.goals_reached;
  summary.simulated_minutes = summary.cycles * run.config.period_s() / 60;
  summary.goals_per_minute =
      summary.simulated_minutes > 0 ? summary.goals_reached / summary.simulated_minutes : 0;
  summary.max_goal_wait = run.max_goal_wait;
  summary.starved_robots = run.starved_robots;
  summary.max_start_shift = run.max_start_shift;
  summary.filter_activity = run.filter_activity;
  return summary;
}

std::vector<LoopTarget> loop_targets() {
  return {{32, 20}, {64, 10}};
}

std::optional<LoopTarget> target_for(const LoopSummary& summary) {
  if (summary.mode != mode_name(LoopMode::full)) return std::nullopt;
  for (const LoopTarget& target : loop_targets())
    if (target.robots == summary.robots && std::abs(target.rate_hz - summary.rate_hz) < 1e-9)
      return target;
  return std::nullopt;
}

std::vector<std::string> target_shortfalls(const LoopSummary& summary, const LoopTarget& target) {
  std::vector<std::string> shortfalls;
  if (!summary.setup_error.empty()) return {"did not run: " + summary.setup_error};
  if (summary.cycles < target.cycles)
    shortfalls.push_back("only " + std::to_string(summary.cycles) + " of " +
                         std::to_string(target.cycles) + " cycles");
  const double within = 100 - summary.miss_percent;
  if (within < target.min_within_deadline_percent)
    shortfalls.push_back(std::to_string(summary.deadline_misses) + " deadline misses");
  if (summary.invalid > 0) shortfalls.push_back(std::to_string(summary.invalid) + " invalid plans");
  const sim::MonitorSummary& c = summary.collisions;
  if (summary.executor == executor_name(LoopExecutor::filtered)) {
    const int static_or_robots = c.robot_robot_collisions + c.robot_obstacle_collisions;
    if (static_or_robots > 0)
      shortfalls.push_back(std::to_string(static_or_robots) +
                           " robot-robot or robot-obstacle collisions");
    if (c.robot_moving_at_fault_contacts > 0)
      shortfalls.push_back(std::to_string(c.robot_moving_at_fault_contacts) + " contacts at fault");
  } else if (c.collisions() > 0) {
    shortfalls.push_back(std::to_string(c.collisions()) + " collisions");
  }
  if (summary.starved_robots > 0)
    shortfalls.push_back(std::to_string(summary.starved_robots) + " starved robots");
  return shortfalls;
}

}  // namespace lf::bench
