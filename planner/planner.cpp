#include "planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "planner/clearance_field.hpp"
#include "planner/cost_to_go.hpp"
#include "planner/lacam.hpp"
#include "planner/metrics.hpp"
#include "planner/motion_primitives.hpp"
#include "planner/moving_obstacles.hpp"
#include "planner/planning_context.hpp"
#include "planner/refiner.hpp"
#include "planner/roadmap.hpp"
#include "planner/worker_pool.hpp"

namespace lf::planner {

namespace {

std::string describe(const Vec3& p) {
  std::ostringstream out;
  out << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
  return out.str();
}

PlanResult invalid(std::string message, Clock::time_point start) {
  PlanResult result;
  result.status = PlanStatus::invalid;
  result.message = std::move(message);
  result.elapsed_ms = milliseconds_since(start);
  return result;
}

std::vector<Path> to_paths(const std::vector<std::vector<Vec3>>& configs, std::size_t agents) {
  std::vector<Path> paths(agents);
  for (std::size_t i = 0; i < agents; ++i) {
    paths[i].reserve(configs.size());
    for (const auto& config : configs) paths[i].push_back(config[i]);
  }
  return paths;
}

bool finite_positive(double value) {
  return std::isfinite(value) && value > 0;
}

// What two agents' bodies need between them, said as the rule that applies.
std::string separation_text(const AgentClasses& classes, std::size_t i, std::size_t j) {
  const RobotBody& a = classes.body(i);
  const RobotBody& b = classes.body(j);
  std::ostringstream out;
  out << a.radius + b.radius << " m";
  if (a.kind != b.kind) out << " horizontally, and the multirotor below the ground robot's top";
  return out.str();
}

// An agent's own body and speed: named by agent and field.
std::optional<std::string> check_agent_parameters(const Instance& instance, std::size_t i) {
  const AgentTask& agent = instance.agents[i];
  const std::string who = "agent " + agent.id + ": ";
  if (!agent.velocity.allFinite()) return who + "velocity must be finite";
  if (agent.radius && !finite_positive(*agent.radius))
    return who + "radius must be positive and finite";
  if (agent.max_speed && !finite_positive(*agent.max_speed))
    return who + "max_speed must be positive and finite";
  if (agent.height && !std::isfinite(*agent.height)) return who + "height must be finite";
  const bool ground = instance.kind_of(i) == RobotKind::ground;
  if (!ground && instance.workspace.planar())
    return who + "kind: a planar workspace holds ground robots only";
  const Vec3 extent = instance.workspace.max - instance.workspace.min;
  const double width = 2 * instance.radius_of(i);
  if (width > extent.x() || width > extent.y() ||
      (!ground && !instance.workspace.planar() && width > extent.z()))
    return who + "radius " + std::to_string(instance.radius_of(i)) + " does not fit the workspace";
  return std::nullopt;
}

}  // namespace

// Problems the search cannot get past, named by agent; the validator checks the same rules
// independently for files, but library callers (the server) rely on these.
std::optional<std::string> check_parameters(const Instance& instance) {
  if (!finite_positive(instance.agent_radius)) return "agent_radius must be positive and finite";
  if (!finite_positive(instance.target_radius)) return "target_radius must be positive and finite";
  if (!finite_positive(instance.travel_distance))
    return "travel_distance must be positive and finite";
  if (!std::isfinite(instance.max_acceleration) || instance.max_acceleration < 0)
    return "max_acceleration must be finite and not negative";
  if (instance.max_acceleration > 0 && !finite_positive(instance.step_duration))
    return "step_duration must be positive and finite with max_acceleration";
  for (const auto* own : {&instance.multirotor_max_acceleration, &instance.ground_max_acceleration})
    if (*own && (!std::isfinite(**own) || **own < 0))
      return "max_acceleration of a kind must be finite and not negative";
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    if (auto problem = check_agent_parameters(instance, i)) return problem;
  if (!instance.workspace.min.allFinite() || !instance.workspace.max.allFinite() ||
      (instance.workspace.min.array() > instance.workspace.max.array()).any())
    return "workspace: min must not exceed max";
  return std::nullopt;
}

std::optional<std::string> check_positions(const Instance& instance, const AgentClasses& classes) {
  const MovingObstacles moving(instance);
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const auto& agent = instance.agents[i];
    const ClearanceField& field = classes.field(i);
    // A measured start may be off the plane; replan() projects it there first (start repair).
    if (instance.kind_of(i) == RobotKind::ground && !instance.workspace.planar() &&
        agent.start.z() != agent.goal.z())
      return "agent " + agent.id +
             ": a ground robot's start must lie in the plane of its goal (z " +
             std::to_string(agent.goal.z()) + ")";
    if (!field.position_valid(agent.start))
      return "agent " + agent.id + ": start " + describe(agent.start) +
             " is outside the workspace or within its radius of an obstacle";
    if (!moving.position_clear(static_cast<int>(i), agent.start))
      return "agent " + agent.id + ": start " + describe(agent.start) +
             " is within its radius of a moving obstacle";
    if (!field.position_valid(agent.goal))
      return "agent " + agent.id + ": goal " + describe(agent.goal) +
             " is outside the workspace or within its radius of an obstacle";
    for (std::size_t j = 0; j < i; ++j) {
      const auto& other = instance.agents[j];
      if (!world::bodies_apart(classes.body(i), agent.start, classes.body(j), other.start))
        return "agents " + other.id + " and " + agent.id + ": starts overlap (closer than " +
               separation_text(classes, i, j) + ")";
      if (!world::bodies_apart(classes.body(i), agent.goal, classes.body(j), other.goal))
        return "agents " + other.id + " and " + agent.id + ": goals overlap (closer than " +
               separation_text(classes, i, j) + ")";
    }
  }
  return std::nullopt;
}

PlanningContext::PlanningContext(const Instance& problem, const PlannerOptions& options)
    : instance(problem),
      // Lines of sight from candidates to roadmap vertices span the neighbourhood radius.
      classes(problem, options.roadmap_spacing, kNeighbourhoodSteps) {}

std::optional<std::string> PlanningContext::prepare_agents(Clock::time_point deadline) {
  // A second call (the starts changed, the goals did not) keeps the tables and their cache.
  const bool same_goals =
      successors.has_value() && costs_to_go.size() == instance.agents.size() &&
      std::equal(
          costs_to_go.begin(), costs_to_go.end(), instance.agents.begin(),
          [](const CostToGo& table, const AgentTask& agent) { return table.goal() == agent.goal; });
  if (!same_goals) {
    successors.reset();
    costs_to_go.clear();
    costs_to_go.reserve(instance.agents.size());
  }
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const AgentTask& agent = instance.agents[i];
    if (Clock::now() >= deadline) return "deadline passed while preparing cost-to-go tables";
    if (!same_goals) costs_to_go.emplace_back(classes.roadmap(i), classes.field(i), agent.goal);
    if (!costs_to_go[i].reachable_from(agent.start, classes.field(i)))
      return "agent " + agent.id + ": goal " + describe(agent.goal) +
             " cannot be reached from its start through free space";
  }
  if (!same_goals) successors.emplace(classes, costs_to_go);
  return std::nullopt;
}

namespace {

// Refiners on every thread of the pool, in epochs: each starts from the best solution so far with
// its own seed and its own lazily filled tables (they are not shared across threads), and the best
// result seeds the next epoch.
void refine_in_parallel(PlanningContext& context, const PlannerOptions& options,
                        Clock::time_point start, Clock::time_point deadline, PlanResult& result) {
  const int workers = options.pool->size() + 1;
  std::vector<std::vector<CostToGo>> tables(workers, context.costs_to_go);
  std::vector<SuccessorCache> caches;
  for (auto& table : tables) caches.emplace_back(context.classes, table);
  for (int epoch = 0; Clock::now() < deadline; ++epoch) {
    const auto remaining = deadline - Clock::now();
    const auto epoch_end =
        Clock::now() + std::max<Clock::duration>(remaining / 4, std::chrono::milliseconds(5));
    std::vector<std::vector<Path>> outcomes(workers);
    std::vector<int> iterations(workers, 0);
    std::vector<std::function<void()>> tasks;
    for (int w = 0; w < workers; ++w) {
      tasks.emplace_back([&, w] {
        Refiner refiner(context.instance, caches[w],
                        options.seed + 7919 * (epoch * workers + w + 1));
        outcomes[w] = refiner.refine(result.paths, std::min(epoch_end, deadline), 0, [](int) {});
        iterations[w] = refiner.stats().iterations;
      });
    }
    options.pool->run(std::move(tasks));
    for (int w = 0; w < workers; ++w) {
      result.refine_iterations += iterations[w];
      const int cost = sum_of_costs(outcomes[w]);
      if (cost < sum_of_costs(result.paths)) {
        result.paths = std::move(outcomes[w]);
        result.cost_trace.push_back({milliseconds_since(start), cost});
      }
    }
  }
}

double duplicate_cell_of(const PlanningContext& context) {
  return std::min(context.classes.min_step(), context.instance.target_radius) / 2;
}

// Branch and bound over LaCAM: searches again from the starts with Monte-Carlo successors, each
// search pruned by the best sum of costs so far, until `until`.
void improve_by_search(PlanningContext& context, const PlannerOptions& options,
                       Clock::time_point start, Clock::time_point until, PlanResult& result) {
  const Instance& instance = context.instance;
  for (std::uint64_t restart = 1; Clock::now() < until; ++restart) {
    const int incumbent = sum_of_costs(result.paths);
    const LacamOptions bounded{.monte_carlo_samples = options.monte_carlo_samples,
                               .cost_bound = incumbent,
                               .step_aside_first = options.step_aside_first};
    Lacam search(instance, *context.successors, options.seed + 7919 * restart,
                 duplicate_cell_of(context), bounded);
    const auto configs = search.solve(until);
    result.high_level_nodes += search.stats().high_level_nodes;
    result.low_level_nodes += search.stats().low_level_nodes;
    ++result.search_restarts;
    if (!configs) continue;
    std::vector<Path> paths = to_paths(*configs, instance.agents.size());
    const int cost = sum_of_costs(paths);
    if (cost >= incumbent) continue;
    result.paths = std::move(paths);
    result.cost_trace.push_back({milliseconds_since(start), cost});
  }
}

}  // namespace

void refine_until_deadline(PlanningContext& context, const PlannerOptions& options,
                           Clock::time_point start, Clock::time_point deadline,
                           PlanResult& result) {
  result.initial_sum_of_costs = sum_of_costs(result.paths);
  result.cost_trace.push_back({result.time_to_first_ms, result.initial_sum_of_costs});
  if (!options.anytime) return;
  if (options.max_refine_iterations <= 0 && options.search_share > 0) {
    const auto now = Clock::now();
    if (now < deadline) {
      const auto share = std::chrono::duration_cast<Clock::duration>(
          (deadline - now) * std::min(1.0, options.search_share));
      improve_by_search(context, options, start, now + share, result);
    }
  }
  if (options.pool != nullptr && options.pool->size() > 0) {
    return refine_in_parallel(context, options, start, deadline, result);
  }
  Refiner refiner(context.instance, *context.successors, options.seed);
  result.paths = refiner.refine(std::move(result.paths), deadline, options.max_refine_iterations,
                                [&](int cost) {
                                  result.cost_trace.push_back({milliseconds_since(start), cost});
                                });
  result.refine_iterations = refiner.stats().iterations;
}

bool search_and_refine(PlanningContext& context, const PlannerOptions& options,
                       Clock::time_point start, Clock::time_point deadline, PlanResult& result,
                       Clock::time_point stalled, Clock::time_point search_until) {
  const Instance& instance = context.instance;
  Lacam search(instance, *context.successors, options.seed, duplicate_cell_of(context),
               {.step_aside_first = options.step_aside_first});
  if (auto configs = search.solve(std::min(deadline, search_until), stalled)) {
    result.status = PlanStatus::solved;
    result.message.clear();  // an earlier pass's
    result.paths = to_paths(*configs, instance.agents.size());
    result.time_to_first_ms = milliseconds_since(start);
    refine_until_deadline(context, options, start, deadline, result);
  } else if (options.partial_on_timeout) {
    const auto prefix = search.best_prefix();
    if (prefix.size() > 1) {
      result.status = PlanStatus::partial;
      result.message = "no solution before the deadline: a prefix of " +
                       std::to_string(prefix.size() - 1) + " steps towards the goals";
      result.paths = to_paths(prefix, instance.agents.size());
    }
  }
  if (result.status == PlanStatus::timeout)
    result.message = options.partial_on_timeout
                         ? "no solution before the deadline, and not one collision-free step "
                           "towards the goals"
                         : "no solution before the deadline";
  result.high_level_nodes += search.stats().high_level_nodes;
  result.low_level_nodes += search.stats().low_level_nodes;
  return search.stalled();
}

PlanResult plan(const Instance& instance, const PlannerOptions& options) {
  const auto start = Clock::now();
  const auto deadline = start + options.time_limit;
  if (auto problem = check_parameters(instance)) return invalid(*problem, start);
  if (instance.agents.empty()) {
    PlanResult result;
    result.status = PlanStatus::solved;
    return result;
  }
  PlanningContext context(instance, options);
  if (auto problem = check_positions(instance, context.classes)) return invalid(*problem, start);
  PlanResult result;
  if (auto problem = context.prepare_agents(deadline)) {
    if (Clock::now() < deadline) return invalid(*problem, start);
  } else {
    result.preprocess_ms = milliseconds_since(start);
    search_and_refine(context, options, start, deadline, result);
  }
  result.elapsed_ms = milliseconds_since(start);
  return result;
}

}  // namespace lf::planner
