#include "bench/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "base/fleet_time.hpp"
#include "bench/filtered_executor.hpp"
#include "bench/lifelong_goals.hpp"
#include "bench/tracking_executor.hpp"
#include "planner/io/instance_scenario.hpp"
#include "planner/replan.hpp"
#include "planner/validator/validator.hpp"
#include "sim_fleet/collision_monitor.hpp"
#include "sim_fleet/random_pedestrians.hpp"

namespace lf::bench {

using planner::Instance;
using planner::Path;
using planner::Vec3;

namespace {

constexpr int kFailuresKeptPerStatus = 10;
constexpr std::size_t kCollisionsKeptPerKind = 10;

// A seed of its own for each random stream, so that e.g. more pedestrians leave the noise alone.
std::uint64_t stream_seed(const LoopConfig& config, const std::string& stream, int index = 0) {
  return instance_seed("loop-" + stream + ":" + std::to_string(config.seed), config.robots, index);
}

std::uint64_t arena_seed(const LoopConfig& config) {
  return instance_seed("loop-arena:" + std::to_string(config.seed), 0, 0);
}

std::vector<Vec3> starts_of(const Instance& instance) {
  std::vector<Vec3> starts;
  for (const auto& agent : instance.agents) starts.push_back(agent.start);
  return starts;
}

std::vector<Vec3> goals_of(const Instance& instance) {
  std::vector<Vec3> goals;
  for (const auto& agent : instance.agents) goals.push_back(agent.goal);
  return goals;
}

std::vector<std::string> ids_of(const Instance& instance) {
  std::vector<std::string> ids;
  for (const auto& agent : instance.agents) ids.push_back(agent.id);
  return ids;
}

// Every robot is its own body for the ground truth (a mixed fleet's differ).
std::vector<sim::MonitoredRobot> monitored_robots(const Instance& instance) {
  std::vector<sim::MonitoredRobot> robots;
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const world::RobotBody body = instance.body_of(i);
    robots.push_back({instance.agents[i].id, body.radius, body.kind, body.height});
  }
  return robots;
}

std::vector<std::string> ids_of(const std::vector<sim::ScriptedObstacle>& pedestrians) {
  std::vector<std::string> ids;
  for (const auto& pedestrian : pedestrians) ids.push_back(pedestrian.spec().id);
  return ids;
}

// lf-sim's random pedestrians in the arena, clear of the robots' starts; throws
// std::invalid_argument when no clear loop fits.
std::vector<sim::ScriptedObstacle> pedestrians_for(const LoopConfig& config,
                                                   const Instance& arena) {
  sim::RandomPedestrianParams params = config.pedestrian;
  params.count = static_cast<std::size_t>(std::max(config.pedestrians, 0));
  params.seed = stream_seed(config, "pedestrians");
  std::vector<sim::ScriptedObstacle> pedestrians;
  for (sim::ScriptedObstacleSpec& spec :
       sim::random_pedestrians(planner::to_scenario(arena), params))
    pedestrians.emplace_back(std::move(spec));
  return pedestrians;
}

// The first few collisions of each kind, for the report.
std::vector<sim::CollisionEvent> first_of_each_kind(const std::vector<sim::CollisionEvent>& all) {
  std::vector<sim::CollisionEvent> kept;
  for (const sim::CollisionEvent& event : all) {
    const auto same_kind = std::count_if(kept.begin(), kept.end(),
                                         [&](const auto& e) { return e.kind == event.kind; });
    if (static_cast<std::size_t>(same_kind) < kCollisionsKeptPerKind) kept.push_back(event);
  }
  return kept;
}

// The request's instance as the plan was made for it: each agent starts where its path does
// (the planner may have repaired a start or picked up the previous plan at a step near it).
Instance as_dispatched(Instance instance, const std::vector<Path>& paths) {
  for (std::size_t i = 0; i < instance.agents.size() && i < paths.size(); ++i)
    if (!paths[i].empty()) instance.agents[i].start = paths[i].front();
  return instance;
}

class ClosedLoop {
 public:
  ClosedLoop(const LoopConfig& config, Instance arena,
             std::vector<sim::ScriptedObstacle> pedestrians, std::vector<LoopObserver*> observers)
      : config_(config),
        arena_(std::move(arena)),
        observers_(std::move(observers)),
        positions_(starts_of(arena_)),
        goals_(goals_of(arena_), config.goal_tolerance_factor * arena_.target_radius, arena_,
               positions_.front(), stream_seed(config, "goals")),
        pedestrians_(std::move(pedestrians)),
        executor_(noise_for(config, arena_), arena_.step_duration, stream_seed(config, "noise")),
        monitor_(monitored_robots(arena_), arena_.obstacles, ids_of(pedestrians_),
                 config.collision) {
    if (config.executor == LoopExecutor::filtered)
      filtered_.emplace(arena_, ids_of(arena_), positions_, noise_for(config, arena_),
                        stream_seed(config, "noise"), config.filtered);
  }

  LoopRun run(std::uint64_t seed_of_arena) {
    run_.config = config_;
    run_.arena_seed = seed_of_arena;
    for (LoopObserver* observer : observers_) observer->started(arena_, pedestrians_);
    notify_tick(0, goals_.update(positions_, 0));
    for (int cycle = 0; cycle < config_.cycles; ++cycle) {
      CycleSample sample = replan_and_dispatch(cycle);
      move(cycle + 1);
      sample.goals_reached = goals_.reached();
      run_.cycles.push_back(sample);
      for (LoopObserver* observer : observers_) observer->cycled(run_);
    }
    finish();
    return std::move(run_);
  }

 private:
  static TrackingNoise noise_for(const LoopConfig& config, const Instance& arena) {
    TrackingNoise noise = config.noise;
    noise.vertical = !arena.workspace.planar();
    return noise;
  }

  planner::ReplanRequest request(int cycle) const {
    planner::ReplanRequest request;
    request.instance = arena_;
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      request.instance.agents[i].start = positions_[i];
      request.instance.agents[i].goal = goals_.goals()[i];
    }
    // The robots are at tick `cycle`, and so are the pedestrians.
    for (const sim::ScriptedObstacle& pedestrian : pedestrians_) {
      const sim::MovingObstacleSighting seen = pedestrian.sighting_at(cycle * config_.period_s());
      planner::MovingObstacle obstacle;
      obstacle.id = seen.id;
      obstacle.shape = seen.shape;
      obstacle.velocity = seen.velocity;
      obstacle.radius_growth = config_.pedestrian_radius_growth;
      std::visit([&](auto& shape) { shape.radius += config_.pedestrian_margin; }, obstacle.shape);
      request.instance.moving_obstacles.push_back(std::move(obstacle));
    }
    if (!plan_.empty()) request.previous = plan_.remaining();
    request.options.seed = stream_seed(config_, "replan", cycle);
    request.options.time_limit =
        std::chrono::milliseconds(static_cast<long>(std::floor(config_.period_ms() + 1e-9)));
    request.options.anytime = config_.mode != LoopMode::no_refine;
    request.reuse_threshold = config_.mode == LoopMode::no_reuse ? -1 : config_.reuse_threshold;
    return request;
  }

  CycleSample replan_and_dispatch(int cycle) {
    const planner::ReplanRequest replan_request = request(cycle);
    const auto started = std::chrono::steady_clock::now();
    planner::ReplanResult result = planner::replan(replan_request);
    const std::chrono::duration<double, std::milli> wall =
        std::chrono::steady_clock::now() - started;

    CycleSample sample = sample_of(result, wall.count(), replan_request.options);
    // Judged against the predictions the planner was given, less the shrinks it reported, and
    // the refuges it took instead of goals.
    const Instance planned = planner::planned_instance(replan_request, result);
    if (result.plan.status == planner::PlanStatus::solved) {
      sample.dispatched =
          valid_plan(cycle, planned, result.plan.paths, planner::SolutionScope::complete);
    } else if (result.plan.status == planner::PlanStatus::partial) {
      sample.dispatched =
          valid_plan(cycle, planned, result.plan.paths, planner::SolutionScope::prefix);
    } else {
      record_failure(cycle, result.plan);
    }
    for (LoopObserver* observer : observers_)
      observer->replanned(cycle, replan_request, result, sample);
    if (sample.dispatched) dispatch(std::move(result.plan.paths));
    return sample;
  }

  static CycleSample sample_of(const planner::ReplanResult& result, double wall_ms,
                               const planner::PlannerOptions& options) {
    CycleSample sample;
    sample.replan_ms = wall_ms;
    sample.planner_ms = result.plan.elapsed_ms;
    sample.limit_ms = static_cast<double>(options.time_limit.count());
    sample.status = result.plan.status;
    sample.reused = result.reused;
    sample.repaired = static_cast<int>(result.repairs.size());
    sample.shrunk_obstacles = static_cast<int>(result.shrunk_obstacles.size());
    sample.refine_iterations = result.plan.refine_iterations;
    return sample;
  }

  // An invalid plan (or prefix) is a planner bug: it is recorded and not dispatched (the robots
  // keep following the previous plan, as after a failed replan).
  bool valid_plan(int cycle, const Instance& requested, const std::vector<Path>& paths,
                  planner::SolutionScope scope) {
    const planner::ValidationReport report =
        planner::validate_solution(as_dispatched(requested, paths), paths, scope);
    if (!report.ok()) run_.invalid_plans.push_back({cycle, report.summary()});
    return report.ok();
  }

  void dispatch(std::vector<Path> paths) {
    for (std::size_t i = 0; i < paths.size(); ++i)
      run_.max_start_shift =
          std::max(run_.max_start_shift, (paths[i].front() - positions_[i]).norm());
    plan_.dispatch(std::move(paths));
  }

  void record_failure(int cycle, const planner::PlanResult& plan) {
    const bool timeout = plan.status == planner::PlanStatus::timeout;
    run_.failures_timeout += timeout;
    run_.failures_invalid += !timeout;
    const int of_this_status = timeout ? run_.failures_timeout : run_.failures_invalid;
    if (of_this_status <= kFailuresKeptPerStatus)
      run_.failures.push_back({cycle, std::string(planner::to_string(plan.status)) +
                                          (plan.message.empty() ? "" : ": " + plan.message)});
  }

  void move(int tick) {
    if (filtered_) {
      move_filtered(tick);
    } else {
      ExecutedStep step = executor_.execute(plan_, positions_);
      observe(tick * config_.period_s(), positions_, step);
      positions_ = std::move(step.executed);
    }
    notify_tick(tick, goals_.update(positions_, tick));
  }

  // The robots, the people and the ground truth go in step at the executor's sub-steps, so that
  // each filter sees the people where they are and contacts are judged when they begin.
  void move_filtered(int tick) {
    filtered_->begin_tick(plan_);
    const double tick_start = (tick - 1) * config_.period_s();
    for (int substep = 0; substep < filtered_->substeps_per_tick(); ++substep) {
      const std::vector<Vec3> before = filtered_->positions();
      const double start = tick_start + substep * filtered_->substep_seconds();
      const ExecutedStep step = filtered_->substep(pedestrians_, start);
      observe(start + filtered_->substep_seconds(), before, step);
    }
    positions_ = filtered_->positions();
  }

  // The ground truth of the moves from `before` as `step` says, arriving `elapsed` seconds into
  // the run, where the pedestrians then are.
  void observe(double elapsed, const std::vector<Vec3>& before, const ExecutedStep& step) {
    shapes_.clear();
    for (const sim::ScriptedObstacle& pedestrian : pedestrians_)
      shapes_.push_back(pedestrian.shape_at(elapsed));
    monitor_.observe_moves(base::nanoseconds(elapsed),
                           {before, step.executed, step.velocities, step.commanded}, shapes_);
  }

  void notify_tick(int tick, const std::vector<int>& new_goals) {
    for (LoopObserver* observer : observers_)
      observer->ticked(tick, positions_, pedestrians_, goals_.goals(), new_goals);
  }

  void finish() {
    run_.collisions = monitor_.summary();
    run_.collision_events = first_of_each_kind(monitor_.events());
    run_.goals_reached = goals_.reached();
    run_.max_goal_wait = goals_.max_wait(config_.cycles);
    run_.starved_robots =
        goals_.robots_waiting_longer_than(config_.starvation_bound, config_.cycles);
    run_.goal_sampling_failures = goals_.sampling_failures();
    for (std::size_t i = 0; i < positions_.size(); ++i)
      run_.longest_wait_per_robot.push_back(goals_.longest_wait(i, config_.cycles));
    run_.unreachable_goal_candidates = goals_.unreachable_candidates();
    if (filtered_) run_.filter_activity = filtered_->activity();
  }

  const LoopConfig& config_;
  Instance arena_;  // static obstacles, parameters, step duration; agents: starts, first goals
  std::vector<LoopObserver*> observers_;
  std::vector<Vec3> positions_;  // executed, at the current tick
  LifelongGoals goals_;
  std::vector<sim::ScriptedObstacle> pedestrians_;  // lf-sim's, walking from the run's start
  TrackingExecutor executor_;
  std::optional<FilteredExecutor> filtered_;  // instead of executor_, when configured
  sim::CollisionMonitor monitor_;             // lf-sim's ground truth, on the executed moves
  std::vector<sim::MovingShape> shapes_;      // the pedestrians at the observed instant
  DispatchedPlan plan_;
  LoopRun run_;
};

}  // namespace

LoopRun run_closed_loop(const LoopConfig& config, const std::vector<LoopObserver*>& observers) {
  ArenaSpec spec = config.arena;
  spec.agents = config.robots;
  const std::uint64_t seed = arena_seed(config);
  GeneratedInstance generated = generate_arena(spec, seed);
  if (!generated.ok()) {
    LoopRun failed;
    failed.config = config;
    failed.arena_seed = seed;
    failed.setup_error = generated.error;
    return failed;
  }
  Instance arena = std::move(*generated.instance);
  arena.step_duration = config.period_s();
  arena.prediction_horizon = config.prediction_horizon_s;
  std::vector<sim::ScriptedObstacle> pedestrians;
  try {
    pedestrians = pedestrians_for(config, arena);
  } catch (const std::invalid_argument& error) {
    LoopRun failed;
    failed.config = config;
    failed.arena_seed = seed;
    failed.setup_error = std::string("pedestrians: ") + error.what();
    return failed;
  }
  return ClosedLoop(config, std::move(arena), std::move(pedestrians), observers).run(seed);
}

}  // namespace lf::bench
