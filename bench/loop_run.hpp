// One closed-loop benchmark run: its configuration, a sample per replan cycle and the executor's
// ground truth. run_closed_loop fills it; summarize_loop_run reduces it to the reported metrics.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/filtered_executor.hpp"
#include "bench/instance_generator.hpp"
#include "bench/tracking_executor.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "sim_fleet/collision_monitor.hpp"
#include "sim_fleet/random_pedestrians.hpp"

namespace lf::bench {

// full: reuse and anytime refinement; no-reuse: ReplanRequest::reuse_threshold = -1; no-refine:
// PlannerOptions::anytime = false (the first solution is returned at once).
enum class LoopMode { full, no_reuse, no_refine };

const char* mode_name(LoopMode mode);
std::optional<LoopMode> parse_mode(std::string_view name);

// kinematic: each robot is put at its next waypoint plus tracking noise (tracking_executor.hpp);
// filtered: double integrators that track the plan through the agents' safety filter
// (filtered_executor.hpp).
enum class LoopExecutor { kinematic, filtered };

const char* executor_name(LoopExecutor executor);
std::optional<LoopExecutor> parse_executor(std::string_view name);

struct LoopConfig {
  int robots = 32;
  double rate_hz = 20;  // replans per second; one plan step per replan period
  int cycles = 2000;
  int pedestrians = 2;  // lf-sim's random pedestrians (RandomPedestrianParams::count)
  std::uint64_t seed = 1;
  LoopMode mode = LoopMode::full;
  LoopExecutor executor = LoopExecutor::kinematic;
  FilteredExecutorOptions filtered;  // for the filtered executor
  ArenaSpec arena;  // 6x6x2 m, 5 poles r=0.2, r=0.2, r_t=0.1, d=0.2; agents = robots
  // lf-sim's --random-pedestrians; count and seed are set from pedestrians and the run's seed.
  sim::RandomPedestrianParams pedestrian;
  // What the planner is told about the pedestrians' uncertainty (MovingObstacle::radius_growth).
  double pedestrian_radius_growth = 0.05;
  // vertical is set from the workspace; the filtered executor draws its disturbance from it.
  TrackingNoise noise;
  sim::CollisionThresholds collision;  // lf-sim's ground truth, judged on the executed moves
  // Arrived when the executed position is within this many r_t of the goal: the planner brings
  // the commanded waypoint within r_t, and the tracking noise may then carry it a little past.
  double goal_tolerance_factor = 1.5;
  int starvation_bound = 600;    // cycles without reaching a goal
  double deadline_slack_ms = 2;  // a replan taking longer than period + this misses
  double reuse_threshold = planner::ReplanRequest{}.reuse_threshold;  // unless no-reuse
  // Instance::prediction_horizon: how far ahead the planner predicts the pedestrians.
  double prediction_horizon_s = planner::Instance{}.prediction_horizon;
  // Added to each pedestrian's radius as the planner is told it (not to the ground truth): plans
  // keep room for the tracking noise, which otherwise takes robots past the collision margin.
  double pedestrian_margin = 0.05;

  double period_s() const { return 1 / rate_hz; }
  double period_ms() const { return 1000 / rate_hz; }
};

// "full n=32 @ 20 Hz", and ", filtered" after it for the filtered executor.
std::string run_label(const LoopConfig& config);

struct CycleSample {
  double replan_ms = 0;   // wall clock of the replan() call, measured around it
  double planner_ms = 0;  // PlanResult::elapsed_ms
  double limit_ms = 0;    // PlannerOptions::time_limit
  planner::PlanStatus status = planner::PlanStatus::timeout;
  bool dispatched = false;   // solved and valid: the robots follow it from this cycle
  bool reused = false;       // ReplanResult::reused
  int repaired = 0;          // robots moved by start repair (ReplanResult::repairs)
  int shrunk_obstacles = 0;  // pedestrians shrunk to fit a robot they came too close to
  int refine_iterations = 0;
  int goals_reached = 0;  // cumulative, after this cycle's move
};

// A replan that went wrong, for the report: its cycle and what the planner or validator said.
struct PlanEvent {
  int cycle = 0;
  std::string what;
};

struct LoopRun {
  LoopConfig config;
  std::uint64_t arena_seed = 0;
  std::string setup_error;  // the arena could not be generated; nothing ran
  std::vector<CycleSample> cycles;
  sim::MonitorSummary collisions;
  // The first few collisions of each kind (their onsets), for reproduction.
  std::vector<sim::CollisionEvent> collision_events;
  int goals_reached = 0;
  int max_goal_wait = 0;                    // cycles, LifelongGoals::max_wait at the end
  int starved_robots = 0;                   // robots whose wait exceeded config.starvation_bound
  std::vector<int> longest_wait_per_robot;  // cycles
  int goal_sampling_failures = 0;
  int unreachable_goal_candidates = 0;
  std::vector<PlanEvent> invalid_plans;  // every one: each is a planner bug
  std::vector<PlanEvent> failures;       // the first few unsolved replans of each status
  int failures_timeout = 0;
  int failures_invalid = 0;
  double max_start_shift = 0;      // largest |dispatched path's first point - executed position|
  FilterActivity filter_activity;  // the filtered executor's; empty for the kinematic one
};

}  // namespace lf::bench
