#include "server/planning_loop.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>

#include "planner/io/instance_json.hpp"
#include "planner/metrics.hpp"
#include "planner/step_dynamics.hpp"
#include "planner/validator/validator.hpp"
#include "server/planning_problem.hpp"

namespace lf::server {

namespace {

using planner::Path;
using planner::PlanStatus;

constexpr std::chrono::seconds kEventKeepAlive{1};  // event-triggered loops still replan this often

// "agent cf03: goal [...] cannot be reached ..." and "agents cf01 and cf03: goals closer ...":
// the robots whose goal the planner refused, the later one of a pair first, if the message names
// them. Of a pair only one may have a goal (the other holding), so each is tried in turn.
std::vector<std::string> robots_with_bad_goal(const std::string& message) {
  if (message.rfind("agent ", 0) == 0) {
    const auto colon = message.find(": goal ");
    if (colon != std::string::npos) return {message.substr(6, colon - 6)};
  }
  if (message.rfind("agents ", 0) == 0 && message.find(": goals ") != std::string::npos) {
    const auto and_at = message.find(" and ");
    const auto colon = message.find(':');
    if (and_at != std::string::npos && colon > and_at)
      return {message.substr(and_at + 5, colon - and_at - 5), message.substr(7, and_at - 7)};
  }
  return {};
}

// A robot farther than this from where the current plan has it is not committed to the plan.
constexpr double kCommitTolerance = 0.15;  // m
// A robot pushed into an obstacle (tracking error, a person) must still be planned out of it: a
// refused start holds the whole fleet, replan after replan. The repair moves robots the least
// distance it can, so a wide bound costs nothing when a small move does.
constexpr double kMaxRepair = 0.75;  // m
// Dispatch and delivery after the planner's deadline, before the new plan may take over.
constexpr TimeMs kDispatchMarginMs = 15;

Vec3 position_on(const Path& path, double step) {
  if (step <= 0) return path.front();
  const auto k = static_cast<std::size_t>(std::floor(step));
  if (k + 1 >= path.size()) return path.back();
  return path[k] + (step - static_cast<double>(k)) * (path[k + 1] - path[k]);
}

Path steps_between(const Path& path, std::size_t from, std::size_t until) {
  Path steps;
  for (std::size_t k = from; k <= until; ++k) steps.push_back(path[std::min(k, path.size() - 1)]);
  return steps;
}

// Moving obstacles as predicted `lead_s` after the snapshot: moved on, their uncertainty grown,
// short-lived ones nearer their end.
void advance_moving_obstacles(planner::Instance& instance, double lead_s) {
  for (auto& moving : instance.moving_obstacles) {
    const Vec3 shift = moving.velocity * std::clamp(moving.stops_after, 0.0, lead_s);
    const double growth = std::max(0.0, moving.radius_growth) * lead_s;
    std::visit(
        [&](auto& shape) {
          using Shape = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<Shape, planner::SphereObstacle>) {
            shape.center += shift;
          } else {
            shape.center += shift.head<2>();
          }
          shape.radius += growth;
        },
        moving.shape);
    // A short-lived prediction runs out from the snapshot on.
    moving.horizon = std::max(0.0, moving.horizon - lead_s);
    moving.stops_after = std::max(0.0, moving.stops_after - lead_s);
  }
}

// The velocity into waypoint k of a plan's path: the step before it, or the plan's start velocity.
Vec3 velocity_into(const FleetPlan& plan, std::size_t robot, std::size_t k) {
  const Path& path = plan.paths[robot];
  const Vec3 start =
      robot < plan.start_velocities.size() ? plan.start_velocities[robot] : Vec3::Zero();
  if (k == 0 || path.size() < 2) return k == 0 ? start : Vec3::Zero();
  const std::size_t at = std::min(k, path.size() - 1);
  if (at < k) return Vec3::Zero();  // resting after the path's end
  return (path[at] - path[at - 1]) / plan.dt;
}

// From `at` moving at `velocity`, braking as hard as the acceleration bound allows until at rest:
// `steps` + 1 waypoints (without a bound, it stops at once).
Path braking_path(const planner::StepDynamics& dynamics, const Vec3& at, const Vec3& velocity,
                  double dt, std::size_t steps) {
  Path path{at};
  Vec3 previous = dynamics.previous_of(at, velocity, dt);
  while (path.size() < steps + 1) {
    const Vec3 next = dynamics.limited() ? dynamics.brake(previous, path.back()) : path.back();
    previous = path.back();
    path.push_back(next);
  }
  return path;
}

Path suffix_from(const Path& path, std::size_t k) {
  if (k >= path.size()) return {path.back()};
  return Path(path.begin() + static_cast<std::ptrdiff_t>(k), path.end());
}

// What is left of `limit` since `started` (at least 1 ms, so that the planner still answers).
std::chrono::milliseconds remaining(std::chrono::milliseconds limit,
                                    std::chrono::steady_clock::time_point started) {
  const auto spent = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::steady_clock::now() - started);
  return std::max(std::chrono::milliseconds(1), limit - spent);
}

}  // namespace

double default_commit_ahead(const planner::Instance& fleet) {
  constexpr double kGroundRobotsCommitAheadS = 0.5;
  return fleet.workspace.planar() ? kGroundRobotsCommitAheadS : LoopSettings{}.commit_ahead_s;
}

bool default_step_aside_first(const planner::Instance& fleet) {
  return fleet.workspace.planar();
}

std::chrono::milliseconds LoopSettings::deadline() const {
  if (time_limit.count() > 0) return time_limit;
  return std::chrono::milliseconds(static_cast<long>(std::floor(900.0 / rate_hz)));
}

PlanningLoop::PlanningLoop(planner::Instance base, FleetModel& fleet, PlanSink sink,
                           LoopSettings settings)
    : base_(std::move(base)), fleet_(fleet), sink_(std::move(sink)), settings_(settings) {
  plan_.dt = base_.step_duration;
}

PlanningLoop::~PlanningLoop() {
  stop();
}

void PlanningLoop::start() {
  if (thread_.joinable()) return;
  thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
}

void PlanningLoop::stop() {
  if (!thread_.joinable()) return;
  thread_.request_stop();
  wake_.notify_all();
  thread_.join();
}

void PlanningLoop::notify() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  wake_.notify_all();
}

void PlanningLoop::set_settings(const LoopSettings& settings) {
  {
    std::lock_guard lock(mutex_);
    settings_ = settings;
    woken_ = true;
  }
  wake_.notify_all();
}

LoopSettings PlanningLoop::settings() const {
  std::lock_guard lock(mutex_);
  return settings_;
}

void PlanningLoop::pause() {
  std::lock_guard lock(mutex_);
  paused_ = true;
}

void PlanningLoop::resume() {
  {
    std::lock_guard lock(mutex_);
    paused_ = false;
    woken_ = true;
  }
  wake_.notify_all();
}

bool PlanningLoop::paused() const {
  std::lock_guard lock(mutex_);
  return paused_;
}

std::size_t PlanningLoop::emergency_stop(bool land) {
  pause();
  FleetPlan plan = hold_plan(fleet_.snapshot(now_ms()), land);
  const std::size_t robots = plan.robots.size();
  publish(plan);
  return robots;
}

LoopStatistics PlanningLoop::statistics() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void PlanningLoop::continue_plan_ids_after(std::uint64_t last) {
  std::lock_guard lock(mutex_);
  next_plan_id_ = std::max(next_plan_id_, last + 1);
}

FleetPlan PlanningLoop::current_plan() const {
  std::lock_guard lock(mutex_);
  return plan_;
}

TimeMs PlanningLoop::now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now().time_since_epoch())
      .count();
}

// Periodic: a replan every period; events wait for the next tick. Event-triggered: a replan on
// each event, but never sooner than a period after the last one (a burst of events is one
// replan), and at least every kEventKeepAlive.
void PlanningLoop::run(std::stop_token stop) {
  auto next = Clock::now();
  auto last_start = Clock::time_point::min();
  std::unique_lock lock(mutex_);
  while (!stop.stop_requested()) {
    wake_.wait_until(lock, stop, next, [&] { return woken_; });
    if (stop.stop_requested()) break;
    const bool event = std::exchange(woken_, false);
    const LoopSettings settings = settings_;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / settings.rate_hz));
    const auto now = Clock::now();
    if (event && now < next) {
      if (settings.trigger == PlanTrigger::periodic) continue;
      if (last_start != Clock::time_point::min() && now < last_start + period) {
        next = std::min(next, last_start + period);
        continue;
      }
    }
    if (paused_) {
      next = now + period;
      continue;
    }
    last_start = now;
    lock.unlock();
    replan_once();
    lock.lock();
    next = now + (settings.trigger == PlanTrigger::periodic
                      ? period
                      : std::chrono::duration_cast<Clock::duration>(kEventKeepAlive));
  }
}

std::vector<Path> PlanningLoop::previous_remainder(const PlanningSnapshot& snapshot) const {
  std::lock_guard lock(mutex_);
  if (plan_.paths.empty() || plan_.robots.size() != snapshot.robots.size()) return {};
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i)
    if (plan_.robots[i] != snapshot.robots[i].id) return {};
  const double elapsed_s = static_cast<double>(snapshot.taken_ms - plan_.t0_ms) / 1000.0;
  const auto k = static_cast<std::size_t>(std::max(0.0, std::floor(elapsed_s / plan_.dt)));
  std::vector<Path> remainder;
  for (const Path& path : plan_.paths) remainder.push_back(suffix_from(path, k));
  return remainder;
}

std::optional<PlanningLoop::Commitment> PlanningLoop::commitment(const PlanningSnapshot& snapshot,
                                                                 TimeMs takeover_ms) const {
  std::lock_guard lock(mutex_);
  if (plan_.paths.empty() || plan_.robots.size() != snapshot.robots.size() || plan_.dt <= 0)
    return std::nullopt;
  const double dt_ms = plan_.dt * 1000.0;
  const double now_step = static_cast<double>(snapshot.taken_ms - plan_.t0_ms) / dt_ms;
  if (now_step < 0) return std::nullopt;
  Commitment commitment;
  commitment.from = static_cast<std::size_t>(std::floor(now_step));
  commitment.until =
      static_cast<std::size_t>(std::ceil(static_cast<double>(takeover_ms - plan_.t0_ms) / dt_ms));
  commitment.until = std::max(commitment.until, commitment.from + 1);
  commitment.t0_ms =
      plan_.t0_ms + static_cast<TimeMs>(std::llround(static_cast<double>(commitment.from) * dt_ms));
  const planner::StepDynamics dynamics = planner::StepDynamics::of(base_);
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i) {
    if (plan_.robots[i] != snapshot.robots[i].id) return std::nullopt;
    const Path& path = plan_.paths[i];
    const Vec3& at = snapshot.robots[i].position;
    if ((position_on(path, now_step) - at).norm() <= kCommitTolerance) {
      commitment.flown.push_back(steps_between(path, commitment.from, commitment.until));
      commitment.remainder.push_back(suffix_from(path, commitment.until));
      commitment.from_velocity.push_back(velocity_into(plan_, i, commitment.from));
      commitment.until_velocity.push_back(velocity_into(plan_, i, commitment.until));
    } else {
      // Off its plan: planned from where it is, braking to a stop until the takeover. The others
      // keep theirs: restarting every robot's plan from its position now would move each
      // reference back by the replan's latency, and one robot dodging a person would unsettle the
      // fleet.
      const Vec3& velocity = snapshot.robots[i].velocity;
      Path braking =
          braking_path(dynamics, at, velocity, plan_.dt, commitment.until - commitment.from);
      const Vec3 last_step = (braking.back() - braking[braking.size() - 2]) / plan_.dt;
      commitment.remainder.push_back({braking.back()});
      commitment.flown.push_back(std::move(braking));
      commitment.from_velocity.push_back(dynamics.limited() ? velocity : Vec3::Zero());
      commitment.until_velocity.push_back(dynamics.limited() ? last_step : Vec3::Zero());
    }
  }
  return commitment;
}

FleetPlan PlanningLoop::hold_plan(const PlanningSnapshot& snapshot, bool land) const {
  FleetPlan plan;
  plan.t0_ms = snapshot.taken_ms;
  plan.dt = base_.step_duration;
  plan.origin = land ? "land" : "hold";
  plan.status = PlanStatus::timeout;
  const double floor_z = base_.workspace.min.z() + base_.agent_radius;
  const planner::StepDynamics dynamics = planner::StepDynamics::of(base_);
  for (const auto& robot : snapshot.robots) {
    plan.robots.push_back(robot.id);
    // A moving robot cannot stop at once: it brakes, then holds (or lands) there.
    Vec3 velocity = dynamics.limited() ? robot.velocity : Vec3::Zero();
    if (base_.workspace.planar()) velocity.z() = 0;
    Path path{robot.position};
    if (dynamics.limited()) {
      const double top_speed = base_.travel_distance / base_.step_duration;
      const auto braking_steps = static_cast<std::size_t>(std::ceil(
                                     top_speed * base_.step_duration / dynamics.max_change)) +
                                 1;
      path = braking_path(dynamics, robot.position, velocity, plan.dt, braking_steps);
    }
    plan.start_velocities.push_back(velocity);
    while (land && !base_.workspace.planar() && path.back().z() > floor_z + 1e-9) {
      Vec3 next = path.back();
      next.z() = std::max(floor_z, next.z() - base_.travel_distance);
      path.push_back(next);
    }
    plan.paths.push_back(std::move(path));
  }
  return plan;
}

// The last plan stays while it is still collision-free against the obstacles now (from where the
// robots should be on it); otherwise everyone holds.
FleetPlan PlanningLoop::fallback(const planner::Instance& instance,
                                 const PlanningSnapshot& snapshot,
                                 const planner::ReplanResult& result) {
  std::vector<Path> remainder = previous_remainder(snapshot);
  FleetPlan plan;
  if (!remainder.empty()) {
    planner::Instance kept = instance;
    std::size_t k = 0;
    {
      std::lock_guard lock(mutex_);
      const double elapsed_s = static_cast<double>(snapshot.taken_ms - plan_.t0_ms) / 1000.0;
      k = static_cast<std::size_t>(std::max(0.0, std::floor(elapsed_s / plan_.dt)));
      for (std::size_t i = 0; i < kept.agents.size() && i < plan_.paths.size(); ++i) {
        kept.agents[i].velocity = velocity_into(plan_, i, k);
        plan.start_velocities.push_back(kept.agents[i].velocity);
      }
    }
    kept.moving_obstacles =
        result.moving_obstacles.empty() ? instance.moving_obstacles : result.moving_obstacles;
    for (std::size_t i = 0; i < kept.agents.size(); ++i)
      kept.agents[i].start = remainder[i].front();
    const auto padded = planner::padded_to_common_length(remainder);
    if (planner::validate_solution(kept, padded, planner::SolutionScope::prefix).ok()) {
      plan.paths = padded;
      plan.origin = "kept";
      {
        std::lock_guard lock(mutex_);
        plan.t0_ms = plan_.t0_ms +
                     static_cast<TimeMs>(std::llround(static_cast<double>(k) * plan_.dt * 1000.0));
      }
      plan.dt = base_.step_duration;
      for (const auto& robot : snapshot.robots) plan.robots.push_back(robot.id);
    }
  }
  if (plan.paths.empty()) {
    plan = hold_plan(snapshot, false);
  }
  plan.status = result.plan.status;
  plan.message = result.plan.message;
  return plan;
}

FleetPlan PlanningLoop::replan_once() {
  const auto started = std::chrono::steady_clock::now();
  const TimeMs now = now_ms();
  // Lost robots and expired obstacles are the owner's to notice and report (the snapshot leaves
  // expired obstacles out anyway).
  fleet_.update_goals(now);
  const PlanningSnapshot snapshot = fleet_.snapshot(now);
  if (snapshot.robots.empty()) return {};
  const LoopSettings settings = this->settings();

  // The problem as it is now; with a commitment the request plans from the takeover instead.
  planner::Instance problem = planning_problem(base_, snapshot, settings.moving);
  planner::ReplanRequest request;
  request.instance = problem;
  request.options.time_limit = settings.deadline();
  request.max_repair = kMaxRepair;
  request.refuge = settings.refuge;
  request.options.step_aside_first = settings.step_aside_first;
  const TimeMs takeover_ms = now + settings.deadline().count() + kDispatchMarginMs +
                             static_cast<TimeMs>(std::llround(settings.commit_ahead_s * 1000.0));
  const std::optional<Commitment> committed = commitment(snapshot, takeover_ms);
  if (committed) {
    // Planned from where the robots will be at the takeover, with the rest of the current plan.
    const TimeMs takeover =
        committed->t0_ms +
        static_cast<TimeMs>(std::llround(static_cast<double>(committed->until - committed->from) *
                                         base_.step_duration * 1000.0));
    for (std::size_t i = 0; i < request.instance.agents.size(); ++i) {
      planner::AgentTask& agent = request.instance.agents[i];
      agent.start = committed->remainder[i].front();
      agent.velocity = committed->until_velocity[i];
      // A robot without a goal holds where it will be, not where it drifted to.
      if (!snapshot.robots[i].goal_id) agent.goal = agent.start;
    }
    advance_moving_obstacles(request.instance,
                             static_cast<double>(takeover - snapshot.taken_ms) / 1000.0);
    request.previous = committed->remainder;
  } else {
    request.previous = previous_remainder(snapshot);
    // Planned from the robots' own velocities (a plan's step may change it only so much).
    if (planner::StepDynamics::of(base_).limited()) {
      const double top_speed = base_.travel_distance / base_.step_duration;
      for (std::size_t i = 0; i < request.instance.agents.size(); ++i) {
        Vec3 velocity = snapshot.robots[i].velocity;
        if (base_.workspace.planar()) velocity.z() = 0;
        if (velocity.norm() > top_speed) velocity *= top_speed / velocity.norm();
        request.instance.agents[i].velocity = velocity;
      }
    }
  }
  {
    std::lock_guard lock(mutex_);
    request.options.seed = next_plan_id_;
  }
  planner::ReplanRequest at_own_radius = request;
  // The margin the final goals allow (idle robots hold at the takeover), for the fallback too.
  const double margin = add_usable_margin(request.instance, settings.robot_margin);
  add_robot_margin(problem, margin);
  planner::ReplanResult result = planner::replan(request);
  if (result.plan.status == PlanStatus::invalid && margin > 0) {
    // Robots can end up closer than the margin allows, boxed in by others so that no start within
    // kMaxRepair has room; held there, every later replan would fail the same way and the whole
    // fleet would wait. Planned at their own radius, they get apart.
    at_own_radius.options.time_limit = remaining(settings.deadline(), started);
    result = planner::replan(at_own_radius);
  }

  FleetPlan plan;
  const PlanStatus status = result.plan.status;
  if (status == PlanStatus::solved || status == PlanStatus::partial) {
    plan.paths = result.plan.paths;
    plan.t0_ms = snapshot.taken_ms;
    for (const planner::AgentTask& agent : request.instance.agents)
      plan.start_velocities.push_back(agent.velocity);
    if (committed) {
      plan.start_velocities = committed->from_velocity;
      // The committed steps first: waypoint k of the dispatched plan stays due at t0 + k dt.
      for (std::size_t i = 0; i < plan.paths.size(); ++i) {
        Path flown = committed->flown[i];
        flown.pop_back();  // the new path starts there (or at its repair)
        plan.paths[i].insert(plan.paths[i].begin(), flown.begin(), flown.end());
      }
      plan.t0_ms = committed->t0_ms;
    }
    plan.origin = planner::to_string(status);
    plan.dt = base_.step_duration;
    plan.status = status;
    plan.message = result.plan.message;
    for (const auto& robot : snapshot.robots) plan.robots.push_back(robot.id);
    for (const auto& refuge : result.refuges) plan.refuges.push_back(refuge.agent);
  } else {
    if (status == PlanStatus::invalid) {
      for (const std::string& robot : robots_with_bad_goal(result.plan.message))
        if (fleet_.fail_goal(robot, now, result.plan.message)) break;
    }
    plan = fallback(problem, snapshot, result);
  }
  if (status != PlanStatus::solved) write_problem(request.instance, request.options.seed);
  plan.solve_ms = result.plan.elapsed_ms;
  plan.reused = result.reused;
  plan.hedges_dropped = result.hedges_dropped;
  plan.sum_of_costs = plan.paths.empty() ? 0 : planner::sum_of_costs(plan.paths);
  publish(plan);
  record(plan, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
                   .count());
  return plan;
}

void PlanningLoop::record_problems(std::filesystem::path dir, std::size_t limit) {
  std::filesystem::create_directories(dir);
  std::lock_guard lock(mutex_);
  problems_dir_ = std::move(dir);
  problems_left_ = limit;
}

void PlanningLoop::write_problem(const planner::Instance& problem, std::uint64_t plan_id) {
  std::filesystem::path file;
  {
    std::lock_guard lock(mutex_);
    if (problems_dir_.empty() || problems_left_ == 0) return;
    --problems_left_;
    file = problems_dir_ / ("problem-" + std::to_string(plan_id) + ".json");
  }
  try {
    planner::write_instance_file(problem, file);
  } catch (const std::exception&) {
    // A post-mortem aid must never stop the loop (a full disk, a map without a file name).
  }
}

void PlanningLoop::publish(FleetPlan& plan) {
  std::lock_guard dispatching(dispatch_mutex_);
  {
    std::lock_guard lock(mutex_);
    plan.plan_id = next_plan_id_++;
    plan_ = plan;
  }
  fleet_.note_plan_dispatched(plan.robots, plan.t0_ms);
  sink_(plan);
}

void PlanningLoop::record(const FleetPlan& plan, double elapsed_ms) {
  std::lock_guard lock(mutex_);
  ++stats_.replans;
  if (plan.origin == "solved") ++stats_.solved;
  if (plan.origin == "partial") ++stats_.partial;
  if (plan.origin == "kept") ++stats_.kept;
  if (plan.origin == "hold") ++stats_.held;
  const bool failed = plan.origin == "kept" || plan.origin == "hold";
  stats_.failed += failed;
  stats_.failed_in_a_row = failed ? stats_.failed_in_a_row + 1 : 0;
  if (elapsed_ms > 1000.0 / settings_.rate_hz) ++stats_.deadline_misses;
  if (plan.hedges_dropped) ++stats_.hedges_dropped;
  stats_.last_solve_ms = plan.solve_ms;
  stats_.last_status = plan.origin;
  stats_.last_message = plan.message;
  stats_.last_refuges = plan.refuges;
  const TimeMs now = now_ms();
  recent_starts_.push_back(now);
  std::erase_if(recent_starts_, [&](TimeMs t) { return now - t > 2000; });
  stats_.achieved_rate_hz = recent_starts_.size() / 2.0;
}

}  // namespace lf::server
