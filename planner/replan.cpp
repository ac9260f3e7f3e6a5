#include "planner/replan.hpp"

#include <algorithm>
#include <cmath>

#include "planner/hold_points.hpp"
#include "planner/metrics.hpp"
#include "planner/moving_obstacles.hpp"
#include "planner/planning_context.hpp"
#include "planner/space_time_search.hpp"
#include "planner/trajectory_table.hpp"

namespace lf::planner {

namespace {

const Vec3& at_step(const Path& path, std::size_t k) {
  return path[std::min(k, path.size() - 1)];
}

struct ReuseChoice {
  std::size_t step = 0;
  double deviation = std::numeric_limits<double>::infinity();
};

// The step of the previous plan closest to where the robots are (max over robots), latest on ties.
ReuseChoice closest_step(const std::vector<Path>& previous, const Instance& instance) {
  ReuseChoice best;
  std::size_t length = 0;
  for (const auto& path : previous) length = std::max(length, path.size());
  for (std::size_t k = 0; k < length; ++k) {
    double deviation = 0;
    for (std::size_t i = 0; i < previous.size(); ++i) {
      deviation = std::max(deviation, (at_step(previous[i], k) - instance.agents[i].start).norm());
    }
    if (deviation <= best.deviation) best = {k, deviation};
  }
  return best;
}

// Holding agents wait where their starts were `repaired` to, not at the drifted positions they
// left, and then give way to other goals (hold_points.hpp). Returns the holding agents whose goal
// is no longer the one `given` had.
std::vector<Displacement> settle_hold_points(Instance& instance, const Instance& given,
                                             const std::vector<Displacement>& repaired,
                                             const AgentClasses& classes) {
  for (const Displacement& displacement : repaired) {
    AgentTask& agent = instance.agents[displacement.agent];
    if (agent.hold) agent.goal = agent.start;
  }
  place_hold_points(instance, classes);
  std::vector<Displacement> moved;
  for (int i = 0; i < static_cast<int>(instance.agents.size()); ++i) {
    const AgentTask& agent = instance.agents[i];
    if (agent.hold && agent.goal != given.agents[i].goal)
      moved.push_back({i, given.agents[i].goal, agent.goal});
  }
  return moved;
}

bool usable_previous(const std::vector<Path>& previous, const Instance& instance) {
  if (previous.size() != instance.agents.size() || previous.empty()) return false;
  return std::all_of(previous.begin(), previous.end(), [](const Path& p) { return !p.empty(); });
}

Path suffix(const Path& path, std::size_t k) {
  if (k >= path.size()) return {path.back()};
  return Path(path.begin() + static_cast<std::ptrdiff_t>(k), path.end());
}

// The kept path still ends at the goal and clears today's obstacles.
bool still_fits(const Path& path, const AgentTask& agent, const Instance& instance,
                const ClearanceField& field) {
  if ((path.back() - agent.goal).norm() > instance.target_radius) return false;
  if (!field.position_valid(path.front())) return false;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (path[k] != path[k + 1] && !field.motion_valid(path[k], path[k + 1], true)) return false;
  }
  return true;
}

// Kept paths of agents that do not fit, or that conflict with another kept path (a previous plan
// from a caller is not trusted blindly), are marked for replanning.
std::vector<int> agents_to_replan(const std::vector<Path>& seed, const Instance& instance,
                                  const AgentClasses& classes) {
  const int n = static_cast<int>(seed.size());
  std::vector<char> replan(n, 0);
  for (int i = 0; i < n; ++i)
    replan[i] = !still_fits(seed[i], instance.agents[i], instance, classes.field(i));
  TrajectoryTable table(instance, classes, seed);
  for (int i = 0; i < n; ++i) {
    if (replan[i]) table.remove(i);
  }
  for (int i = 0; i < n; ++i) {
    if (replan[i]) continue;
    table.remove(i);
    const Path& path = seed[i];
    const int end = static_cast<int>(path.size()) - 1;
    bool free = table.rest_free(i, table.previous_on(i, path, end), path.back(), end);
    for (std::size_t k = 0; free && k + 1 < path.size(); ++k) {
      const int t = static_cast<int>(k);
      free = table.move_free(i, table.previous_on(i, path, t), path[k], path[k + 1], t);
    }
    if (free) {
      table.insert(i, path);
    } else {
      replan[i] = 1;
    }
  }
  std::vector<int> agents;
  for (int i = 0; i < n; ++i) {
    if (replan[i]) agents.push_back(i);
  }
  return agents;
}

// Keeps the previous plan from step k, and plans the agents that need it among the kept paths
// with the space-time search. Nothing when one of them finds no path.
std::optional<std::vector<Path>> reuse(PlanningContext& context, std::vector<Path> seed,
                                       const std::vector<int>& replanned,
                                       Clock::time_point deadline) {
  const Instance& instance = context.instance;
  TrajectoryTable table(instance, context.classes, seed);
  for (int agent : replanned) table.remove(agent);
  for (int agent : replanned) {
    SpaceTimeLimits limits;
    limits.max_steps = table.horizon() + 2 * cost_lower_bound(instance, agent) + 32;
    limits.max_expansions = 8000;
    limits.deadline = deadline;
    auto path = find_space_time_path(agent, table.before_start(agent), instance.agents[agent].start,
                                     instance, *context.successors, table, limits);
    if (!path) return std::nullopt;
    seed[agent] = *path;
    table.insert(agent, std::move(*path));
  }
  return padded_to_common_length(std::move(seed));
}

bool is_hedge(const MovingObstacle& moving) {
  return moving.hedge;
}

// Steps of a partial plan's prefix (0 for anything else).
std::size_t prefix_steps(const ReplanResult& result) {
  if (result.plan.status != PlanStatus::partial) return 0;
  std::size_t steps = 0;
  for (const Path& path : result.plan.paths) steps = std::max(steps, path.size());
  return steps == 0 ? 0 : steps - 1;
}

// One replan of the request's problem as given; the search gives up at `search_until` if it has no
// solution by then.
// One pass of a replan, from the request's problem (and the previous plan while it still fits) to
// a plan by the deadline; run() takes its stages in order.
class ReplanPass {
 public:
  ReplanPass(const ReplanRequest& request, Clock::time_point search_until)
      : request_(request),
        search_until_(search_until),
        start_(Clock::now()),
        deadline_(start_ +
                  std::max<Clock::duration>(request.options.time_limit - request.teardown_reserve,
                                            Clock::duration::zero())),
        instance_(request.instance) {}

  ReplanResult run();

 private:
  ReplanResult refuse(std::string message, PlanStatus status = PlanStatus::invalid);
  ReplanResult refuse_unprepared(std::string message) {
    return refuse(std::move(message),
                  Clock::now() < deadline_ ? PlanStatus::invalid : PlanStatus::timeout);
  }
  void fit_moving_obstacles(Backing backing);
  // m/s: the slowest agent's top speed. Cuts recover at a share of it, which every robot of a
  // mixed fleet can then win back.
  double slowest_top_speed() const {
    return context_->classes.min_step() / instance_.step_duration;
  }
  // Once the starts are final and the agents prepared: robots the search would find trapped at
  // its root (no step of theirs clear of every moving obstacle) hold still through step 0.
  void release_trapped_agents();
  // The previous plan from its step closest to the robots, when near enough: the search's seed,
  // and the starts and velocities it joins at.
  std::vector<Path> seed_from_previous();
  // Starts moved out of obstacles and each other, and hold points settled; false when the
  // starts cannot be repaired (the refusal is in result_).
  bool repair();
  // Refuges, then each agent's cost-to-go; the refusal's message when an agent cannot be.
  std::optional<std::string> prepare();
  // The previous plan kept for most robots and only those it no longer fits replanned; false
  // when that is not worth it or fails, with the starts back at the robots' own.
  bool solved_from_seed(std::vector<Path> seed);
  // The reused configuration no longer fits (a moving obstacle came close): plan afresh.
  ReplanResult afresh() const;
  void search();

  const ReplanRequest& request_;
  Clock::time_point search_until_, start_, deadline_;
  ReplanResult result_;
  Instance instance_;
  std::optional<PlanningContext> context_;  // built once the problem is checked
};

ReplanResult ReplanPass::refuse(std::string message, PlanStatus status) {
  result_.plan.status = status;
  result_.plan.message = std::move(message);
  result_.plan.elapsed_ms = milliseconds_since(start_);
  return result_;
}

void ReplanPass::fit_moving_obstacles(Backing backing) {
  instance_.moving_obstacles = request_.instance.moving_obstacles;
  if (instance_.step_duration > 0) {
    result_.shrunk_obstacles = fit_moving_obstacles_to_starts(
        instance_, request_.deficit_recovery_fraction * slowest_top_speed(),
        [&](int agent, const Vec3& p, const Vec3& q) {
          const ClearanceField& field = context_->classes.field(agent);
          return field.position_valid(q) && field.motion_valid(p, q);
        },
        backing, Dip{request_.deficit_dip, request_.deficit_dip_max_cut});
  }
  result_.moving_obstacles = instance_.moving_obstacles;
}

void ReplanPass::release_trapped_agents() {
  if (instance_.step_duration <= 0) return;
  const MovingObstacles moving(instance_);
  if (moving.empty() || moving.horizon_steps() == 0) return;
  std::vector<int> trapped;
  for (int i = 0; i < static_cast<int>(instance_.agents.size()); ++i) {
    const Vec3& from = instance_.agents[i].start;
    if (!context_->successors->any_step(
            i, from, [&](const Candidate& c) { return moving.move_clear(i, from, c.position, 0); }))
      trapped.push_back(i);
  }
  for (ShrunkObstacle& cut : let_agents_hold(
           instance_, request_.deficit_recovery_fraction * slowest_top_speed(), trapped))
    result_.shrunk_obstacles.push_back(std::move(cut));
  result_.moving_obstacles = instance_.moving_obstacles;
}

std::vector<Path> ReplanPass::seed_from_previous() {
  std::vector<Path> seed;
  if (!usable_previous(request_.previous, instance_)) return seed;
  const ReuseChoice choice = closest_step(request_.previous, instance_);
  if (choice.deviation > request_.reuse_threshold) return seed;
  result_.reused = true;
  result_.reused_from_step = static_cast<int>(choice.step);
  result_.reuse_deviation = choice.deviation;
  for (std::size_t i = 0; i < instance_.agents.size(); ++i) {
    const Path& previous = request_.previous[i];
    seed.push_back(suffix(previous, choice.step));
    instance_.agents[i].start = seed.back().front();
    // Joined with continuous velocity: the kept plan's own step into its step k.
    if (choice.step > 0 && instance_.step_duration > 0)
      instance_.agents[i].velocity =
          (at_step(previous, choice.step) - at_step(previous, choice.step - 1)) /
          instance_.step_duration;
  }
  return seed;
}

bool ReplanPass::repair() {
  const RepairOutcome repair =
      repair_starts(instance_, context_->classes, request_.max_repair, request_.options.seed);
  result_.repairs = repair.moved;
  if (!repair.feasible) {
    refuse(repair.message);
    return false;
  }
  result_.held =
      settle_hold_points(instance_, request_.instance, result_.repairs, context_->classes);
  return true;
}

std::optional<std::string> ReplanPass::prepare() {
  result_.refuges =
      move_goals_out_of_the_way(instance_, context_->classes, request_.refuge, deadline_);
  auto unprepared = context_->prepare_agents(deadline_);
  if (unprepared && !result_.refuges.empty() && Clock::now() < deadline_) {
    // A refuge the roadmap does not reach: plan to the goals themselves.
    set_goals(instance_, result_.refuges, &GoalRefuge::goal);
    result_.refuges.clear();
    unprepared = context_->prepare_agents(deadline_);
  }
  return unprepared;
}

bool ReplanPass::solved_from_seed(std::vector<Path> seed) {
  result_.replanned = agents_to_replan(seed, instance_, context_->classes);
  // Single-agent searches one after another pay off for a few agents; for many, or when they
  // take long, the full search from the robots' positions is the better use of the time.
  const std::size_t most = std::max<std::size_t>(4, instance_.agents.size() / 4);
  const auto reuse_deadline = start_ + (deadline_ - start_) * 2 / 5;
  std::optional<std::vector<Path>> paths;
  if (result_.replanned.size() <= most)
    paths = reuse(*context_, std::move(seed), result_.replanned, reuse_deadline);
  if (paths) {
    result_.plan.status = PlanStatus::solved;
    result_.plan.paths = std::move(*paths);
    result_.plan.time_to_first_ms = milliseconds_since(start_);
    refine_until_deadline(*context_, request_.options, start_, deadline_, result_.plan);
    return true;
  }
  result_.reused = false;  // fall back to a full search from the robots' own positions
  result_.replanned.clear();
  for (std::size_t i = 0; i < instance_.agents.size(); ++i) {
    instance_.agents[i].start = request_.instance.agents[i].start;
    instance_.agents[i].velocity = request_.instance.agents[i].velocity;
  }
  return false;
}

ReplanResult ReplanPass::afresh() const {
  ReplanRequest fresh = request_;
  fresh.previous.clear();
  fresh.options.time_limit =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::max<Clock::duration>(
          deadline_ + request_.teardown_reserve - Clock::now(), Clock::duration::zero()));
  return ReplanPass(fresh, search_until_).run();
}

void ReplanPass::search() {
  const auto stalled = instance_.moving_obstacles.empty() ? Clock::time_point::max()
                                                          : start_ + (deadline_ - start_) * 2 / 5;
  if (search_and_refine(*context_, request_.options, start_, deadline_, result_.plan, stalled,
                        search_until_)) {
    // Not one configuration beyond the starts: robots backing away from a pedestrian may have
    // no way out but through the others. Let them hold still through step 0 instead.
    fit_moving_obstacles(Backing::never);
    search_and_refine(*context_, request_.options, start_, deadline_, result_.plan,
                      Clock::time_point::max(), search_until_);
  }
}

ReplanResult ReplanPass::run() {
  if (auto problem = check_parameters(instance_)) return refuse(*problem);
  if (instance_.agents.empty()) {
    result_.plan = plan(instance_, request_.options);
    return result_;
  }
  context_.emplace(instance_, request_.options);
  fit_moving_obstacles(Backing::where_possible);
  std::vector<Path> seed = seed_from_previous();
  if (!result_.reused && !repair()) return result_;
  if (result_.reused)
    result_.held =
        settle_hold_points(instance_, request_.instance, result_.repairs, context_->classes);
  if (auto problem = check_positions(instance_, context_->classes)) {
    if (!result_.reused) return refuse(*problem);
    return afresh();
  }
  if (auto unprepared = prepare()) return refuse_unprepared(*unprepared);
  result_.plan.preprocess_ms = milliseconds_since(start_);
  release_trapped_agents();
  if (result_.reused && !solved_from_seed(std::move(seed))) {
    if (!repair()) return result_;
    if (auto problem = context_->prepare_agents(deadline_)) return refuse_unprepared(*problem);
    release_trapped_agents();
  }
  if (result_.plan.status != PlanStatus::solved) search();
  result_.plan.elapsed_ms = milliseconds_since(start_);
  for (const AgentTask& agent : instance_.agents)
    result_.start_velocities.push_back(agent.velocity);
  return result_;
}

ReplanResult replan_pass(const ReplanRequest& request, Clock::time_point search_until) {
  return ReplanPass(request, search_until).run();
}

}  // namespace

ReplanResult replan(const ReplanRequest& request) {
  const auto& moving = request.instance.moving_obstacles;
  if (!(request.hedge_share > 0 && request.hedge_share < 1) ||
      std::none_of(moving.begin(), moving.end(), is_hedge))
    return replan_pass(request, Clock::time_point::max());
  const auto start = Clock::now();
  const auto share =
      std::chrono::duration_cast<Clock::duration>(request.options.time_limit * request.hedge_share);
  ReplanResult hedged = replan_pass(request, start + share);
  const PlanStatus status = hedged.plan.status;
  if (status == PlanStatus::solved || status == PlanStatus::invalid) return hedged;
  ReplanRequest relaxed = request;
  std::erase_if(relaxed.instance.moving_obstacles, is_hedge);
  relaxed.options.time_limit =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::max<Clock::duration>(
          request.options.time_limit - (Clock::now() - start), Clock::duration::zero()));
  ReplanResult unhedged = replan_pass(relaxed, Clock::time_point::max());
  unhedged.hedges_dropped = true;
  // Unsolved both ways: the longer prefix, the hedged one on ties.
  ReplanResult& chosen =
      unhedged.plan.status == PlanStatus::solved || prefix_steps(unhedged) > prefix_steps(hedged)
          ? unhedged
          : hedged;
  chosen.plan.elapsed_ms = milliseconds_since(start);
  return std::move(chosen);
}

Instance planned_instance(const ReplanRequest& request, const ReplanResult& result) {
  Instance planned = request.instance;
  planned.moving_obstacles = result.moving_obstacles;
  for (std::size_t i = 0; i < planned.agents.size() && i < result.plan.paths.size(); ++i)
    if (!result.plan.paths[i].empty()) planned.agents[i].start = result.plan.paths[i].front();
  for (std::size_t i = 0; i < planned.agents.size() && i < result.start_velocities.size(); ++i)
    planned.agents[i].velocity = result.start_velocities[i];
  for (const Displacement& held : result.held) planned.agents[held.agent].goal = held.to;
  set_goals(planned, result.refuges, &GoalRefuge::refuge);
  return planned;
}

}  // namespace lf::planner
