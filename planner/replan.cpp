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
                                             const ClearanceField& field) {
  for (const Displacement& displacement : repaired) {
    AgentTask& agent = instance.agents[displacement.agent];
    if (agent.hold) agent.goal = agent.start;
  }
  place_hold_points(instance, field);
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
                                  const ClearanceField& field) {
  const int n = static_cast<int>(seed.size());
  std::vector<char> replan(n, 0);
  for (int i = 0; i < n; ++i) replan[i] = !still_fits(seed[i], instance.agents[i], instance, field);
  TrajectoryTable table(instance, seed);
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
  TrajectoryTable table(instance, seed);
  for (int agent : replanned) table.remove(agent);
  for (int agent : replanned) {
    SpaceTimeLimits limits;
    limits.max_steps =
        table.horizon() + 2 * cost_lower_bound(instance.agents[agent], instance) + 32;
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
ReplanResult replan_pass(const ReplanRequest& request, Clock::time_point search_until) {
  const auto start = Clock::now();
  const auto deadline =
      start + std::max<Clock::duration>(request.options.time_limit - request.teardown_reserve,
                                        Clock::duration::zero());
  ReplanResult result;
  Instance instance = request.instance;
  auto refuse = [&](std::string message, PlanStatus status = PlanStatus::invalid) {
    result.plan.status = status;
    result.plan.message = std::move(message);
    result.plan.elapsed_ms = milliseconds_since(start);
    return result;
  };
  if (auto problem = check_parameters(instance)) return refuse(*problem);
  if (instance.agents.empty()) {
    result.plan = plan(instance, request.options);
    return result;
  }
  PlanningContext context(instance, request.options);
  const auto fit_moving_obstacles = [&](Backing backing) {
    instance.moving_obstacles = request.instance.moving_obstacles;
    if (instance.step_duration > 0) {
      const double top_speed = instance.travel_distance / instance.step_duration;
      result.shrunk_obstacles = fit_moving_obstacles_to_starts(
          instance, request.deficit_recovery_fraction * top_speed,
          [&](const Vec3& p, const Vec3& q) {
            return context.field.position_valid(q) && context.field.motion_valid(p, q);
          },
          backing, Dip{request.deficit_dip, request.deficit_dip_max_cut});
    }
    result.moving_obstacles = instance.moving_obstacles;
  };
  fit_moving_obstacles(Backing::where_possible);
  // Once the starts are final and the agents prepared: robots the search would find trapped at
  // its root (no step of theirs clear of every moving obstacle) hold still through step 0.
  const auto release_trapped_agents = [&] {
    if (instance.step_duration <= 0) return;
    const MovingObstacles moving(instance);
    if (moving.empty() || moving.horizon_steps() == 0) return;
    std::vector<int> trapped;
    for (int i = 0; i < static_cast<int>(instance.agents.size()); ++i) {
      const Vec3& from = instance.agents[i].start;
      if (!context.successors->any_step(i, from, [&](const Candidate& c) {
            return moving.move_clear(i, from, c.position, 0);
          }))
        trapped.push_back(i);
    }
    const double top_speed = instance.travel_distance / instance.step_duration;
    for (ShrunkObstacle& cut :
         let_agents_hold(instance, request.deficit_recovery_fraction * top_speed, trapped))
      result.shrunk_obstacles.push_back(std::move(cut));
    result.moving_obstacles = instance.moving_obstacles;
  };
  std::vector<Path> seed;
  if (usable_previous(request.previous, instance)) {
    const ReuseChoice choice = closest_step(request.previous, instance);
    if (choice.deviation <= request.reuse_threshold) {
      result.reused = true;
      result.reused_from_step = static_cast<int>(choice.step);
      result.reuse_deviation = choice.deviation;
      for (std::size_t i = 0; i < instance.agents.size(); ++i) {
        seed.push_back(suffix(request.previous[i], choice.step));
        instance.agents[i].start = seed.back().front();
        // Joined with continuous velocity: the kept plan's own step into its step k.
        if (choice.step > 0 && instance.step_duration > 0)
          instance.agents[i].velocity = (at_step(request.previous[i], choice.step) -
                                         at_step(request.previous[i], choice.step - 1)) /
                                        instance.step_duration;
      }
    }
  }
  if (!result.reused) {
    const RepairOutcome repair =
        repair_starts(instance, context.field, request.max_repair, request.options.seed);
    result.repairs = repair.moved;
    if (!repair.feasible) return refuse(repair.message);
  }
  result.held = settle_hold_points(instance, request.instance, result.repairs, context.field);
  if (auto problem = check_positions(instance, context.field)) {
    if (!result.reused) return refuse(*problem);
    // The reused configuration no longer fits (a moving obstacle came close): plan afresh.
    result = ReplanResult{};
    ReplanRequest fresh = request;
    fresh.previous.clear();
    fresh.options.time_limit =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::max<Clock::duration>(
            deadline + request.teardown_reserve - Clock::now(), Clock::duration::zero()));
    return replan_pass(fresh, search_until);
  }
  result.refuges = move_goals_out_of_the_way(instance, context.field, request.refuge, deadline);
  auto unprepared = context.prepare_agents(deadline);
  if (unprepared && !result.refuges.empty() && Clock::now() < deadline) {
    // A refuge the roadmap does not reach: plan to the goals themselves.
    set_goals(instance, result.refuges, &GoalRefuge::goal);
    result.refuges.clear();
    unprepared = context.prepare_agents(deadline);
  }
  if (unprepared) {
    return refuse(*unprepared, Clock::now() < deadline ? PlanStatus::invalid : PlanStatus::timeout);
  }
  result.plan.preprocess_ms = milliseconds_since(start);
  release_trapped_agents();
  if (result.reused) {
    result.replanned = agents_to_replan(seed, instance, context.field);
    // Single-agent searches one after another pay off for a few agents; for many, or when they
    // take long, the full search from the robots' positions is the better use of the time.
    const std::size_t most = std::max<std::size_t>(4, instance.agents.size() / 4);
    const auto reuse_deadline = start + (deadline - start) * 2 / 5;
    std::optional<std::vector<Path>> paths;
    if (result.replanned.size() <= most)
      paths = reuse(context, std::move(seed), result.replanned, reuse_deadline);
    if (paths) {
      result.plan.status = PlanStatus::solved;
      result.plan.paths = std::move(*paths);
      result.plan.time_to_first_ms = milliseconds_since(start);
      refine_until_deadline(context, request.options, start, deadline, result.plan);
    } else {
      result.reused = false;  // fall back to a full search from the robots' own positions
      result.replanned.clear();
      for (std::size_t i = 0; i < instance.agents.size(); ++i) {
        instance.agents[i].start = request.instance.agents[i].start;
        instance.agents[i].velocity = request.instance.agents[i].velocity;
      }
      const RepairOutcome repair =
          repair_starts(instance, context.field, request.max_repair, request.options.seed);
      result.repairs = repair.moved;
      if (!repair.feasible) return refuse(repair.message);
      result.held = settle_hold_points(instance, request.instance, result.repairs, context.field);
      if (auto problem = context.prepare_agents(deadline)) {
        return refuse(*problem,
                      Clock::now() < deadline ? PlanStatus::invalid : PlanStatus::timeout);
      }
      release_trapped_agents();
    }
  }
  if (result.plan.status != PlanStatus::solved) {
    const auto stalled = instance.moving_obstacles.empty() ? Clock::time_point::max()
                                                           : start + (deadline - start) * 2 / 5;
    if (search_and_refine(context, request.options, start, deadline, result.plan, stalled,
                          search_until)) {
      // Not one configuration beyond the starts: robots backing away from a pedestrian may have
      // no way out but through the others. Let them hold still through step 0 instead.
      fit_moving_obstacles(Backing::never);
      search_and_refine(context, request.options, start, deadline, result.plan,
                        Clock::time_point::max(), search_until);
    }
  }
  result.plan.elapsed_ms = milliseconds_since(start);
  for (const AgentTask& agent : instance.agents) result.start_velocities.push_back(agent.velocity);
  return result;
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
