#include "server/planning_loop.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>

#include "planner/io/instance_json.hpp"
#include "planner/metrics.hpp"
#include "planner/step_dynamics.hpp"
#include "server/fallback_plan.hpp"
#include "server/hold_plan.hpp"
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

// A robot pushed into an obstacle (tracking error, a person) must still be planned out of it: a
// refused start holds the whole fleet, replan after replan. The repair moves robots the least
// distance it can, so a wide bound costs nothing when a small move does.
constexpr double kMaxRepair = 0.75;  // m
// Dispatch and delivery after the planner's deadline, before the new plan may take over.
constexpr TimeMs kDispatchMarginMs = 15;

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
  FleetPlan plan = hold_plan(base_, fleet_.snapshot(now_ms()), land);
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
// replan), and at least every kEventKeepAlive. One-shot: ticks as periodic, but replans only for
// a goal set not yet solved.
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
      if (settings.trigger != PlanTrigger::event) continue;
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
    if (settings.trigger != PlanTrigger::one_shot || !goal_set_planned()) replan_once();
    lock.lock();
    next = now + (settings.trigger != PlanTrigger::event
                      ? period
                      : std::chrono::duration_cast<Clock::duration>(kEventKeepAlive));
  }
}

// The request for the problem as it is now. With a commitment it plans from where the robots
// will be at the takeover, with the rest of the current plan; without one, from the robots' own
// velocities (a plan's step may change it only so much).
planner::ReplanRequest PlanningLoop::request_for(const planner::Instance& problem,
                                                 const PlanningSnapshot& snapshot,
                                                 const LoopSettings& settings,
                                                 const std::optional<Commitment>& committed,
                                                 const FleetPlan& current) const {
  planner::ReplanRequest request;
  request.instance = problem;
  request.options.time_limit = settings.deadline();
  request.max_repair = kMaxRepair;
  request.refuge = settings.refuge;
  // One-shot plans each goal set to its goals, once: a refuge would be where a robot waits for
  // good, since nothing replans it.
  if (settings.trigger == PlanTrigger::one_shot) request.refuge.move_goals = false;
  request.options.step_aside_first = settings.step_aside_first;
  if (committed) {
    const TimeMs takeover = takeover_time(*committed, base_.step_duration);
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
    return request;
  }
  request.previous = remainder_of(current, snapshot);
  if (planner::StepDynamics::of(base_).limited()) {
    for (std::size_t i = 0; i < request.instance.agents.size(); ++i) {
      // Each robot's own top speed: a mixed fleet's robots differ.
      const double top_speed = request.instance.step_of(i) / base_.step_duration;
      Vec3 velocity = snapshot.robots[i].velocity;
      if (request.instance.kind_of(i) == planner::RobotKind::ground) velocity.z() = 0;
      if (velocity.norm() > top_speed) velocity *= top_speed / velocity.norm();
      request.instance.agents[i].velocity = velocity;
    }
  }
  return request;
}

// The planner's plan as the fleet's, behind the committed steps if any.
FleetPlan PlanningLoop::dispatched(const planner::ReplanResult& result,
                                   const planner::ReplanRequest& request,
                                   const PlanningSnapshot& snapshot,
                                   const std::optional<Commitment>& committed) const {
  FleetPlan plan;
  const PlanStatus status = result.plan.status;
  plan.paths = result.plan.paths;
  plan.t0_ms = snapshot.taken_ms;
  for (const planner::AgentTask& agent : request.instance.agents)
    plan.start_velocities.push_back(agent.velocity);
  if (committed) join_after(*committed, plan);
  plan.origin = planner::to_string(status);
  plan.dt = base_.step_duration;
  plan.status = status;
  plan.message = result.plan.message;
  for (const auto& robot : snapshot.robots) plan.robots.push_back(robot.id);
  for (const auto& refuge : result.refuges) plan.refuges.push_back(refuge.agent);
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
  const FleetPlan current = current_plan();
  planner::Instance problem = planning_problem(base_, snapshot, settings.moving);
  const TimeMs takeover_ms = now + settings.deadline().count() + kDispatchMarginMs +
                             static_cast<TimeMs>(std::llround(settings.commit_ahead_s * 1000.0));
  const std::optional<Commitment> committed = commit_to(current, base_, snapshot, takeover_ms);
  planner::ReplanRequest request = request_for(problem, snapshot, settings, committed, current);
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
  const PlanStatus status = result.plan.status;
  FleetPlan plan;
  if (status == PlanStatus::solved || status == PlanStatus::partial) {
    plan = dispatched(result, request, snapshot, committed);
  } else {
    if (status == PlanStatus::invalid) {
      for (const std::string& robot : robots_with_bad_goal(result.plan.message))
        if (fleet_.fail_goal(robot, now, result.plan.message)) break;
    }
    plan = fallback_plan(current_plan(), base_, problem, snapshot, result);
  }
  if (status != PlanStatus::solved) write_problem(request.instance, request.options.seed);
  plan.solve_ms = result.plan.elapsed_ms;
  plan.reused = result.reused;
  plan.hedges_dropped = result.hedges_dropped;
  plan.sum_of_costs = plan.paths.empty() ? 0 : planner::sum_of_costs(plan.paths);
  if (status == PlanStatus::solved) note_goal_set(snapshot);
  publish(plan);
  record(plan, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
                   .count());
  return plan;
}

bool PlanningLoop::goal_set_planned() {
  const TimeMs now = now_ms();
  fleet_.update_goals(now);  // synchronous goals start together here, as before a replan
  const PlanningSnapshot snapshot = fleet_.snapshot(now);
  std::lock_guard lock(mutex_);
  if (!goal_set_solved_) return false;
  return std::all_of(snapshot.robots.begin(), snapshot.robots.end(), [&](const auto& robot) {
    return !robot.goal_id || std::find(planned_goals_.begin(), planned_goals_.end(),
                                       *robot.goal_id) != planned_goals_.end();
  });
}

void PlanningLoop::note_goal_set(const PlanningSnapshot& snapshot) {
  std::lock_guard lock(mutex_);
  planned_goals_.clear();
  for (const auto& robot : snapshot.robots)
    if (robot.goal_id) planned_goals_.push_back(*robot.goal_id);
  goal_set_solved_ = true;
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
