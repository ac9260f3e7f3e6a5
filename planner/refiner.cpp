#include "planner/refiner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "planner/metrics.hpp"
#include "planner/space_time_search.hpp"
#include "planner/steered_successors.hpp"

namespace lf::planner {

namespace {

using Clock = std::chrono::steady_clock;

// Paths without their trailing rest: the table lets agents rest after their path ends.
Path trimmed(const Path& path) {
  return Path(path.begin(), path.begin() + path_cost(path) + 1);
}

int cost_of(const TrajectoryTable& table, const std::vector<int>& agents) {
  int total = 0;
  for (int agent : agents) total += path_cost(table.path(agent));
  return total;
}

std::vector<Path> paths_of(const TrajectoryTable& table, std::size_t agents) {
  std::vector<Path> paths;
  for (std::size_t i = 0; i < agents; ++i) paths.push_back(table.path(static_cast<int>(i)));
  return padded_to_common_length(std::move(paths));
}

constexpr std::size_t kNeighbourhood = 4;
constexpr double kSmoothingShare = 0.5;  // of iterations spent smoothing one path
constexpr double kSkipProbability = 0.3;

}  // namespace

Refiner::Refiner(const Instance& instance, SuccessorCache& successors, std::uint64_t seed)
    : instance_(instance), successors_(successors), rng_(seed) {
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    lower_bounds_.push_back(cost_lower_bound(instance, i));
}

std::vector<Path> Refiner::refine(std::vector<Path> paths, Clock::time_point deadline,
                                  int max_iterations,
                                  const std::function<void(int)>& on_improvement) {
  const std::size_t n = paths.size();
  if (n == 0) return paths;
  for (auto& path : paths) path = trimmed(path);
  TrajectoryTable table(instance_, successors_.classes(), std::move(paths));
  std::vector<int> everyone(n);
  std::iota(everyone.begin(), everyone.end(), 0);
  int best = cost_of(table, everyone);
  while (Clock::now() < deadline && best > 0 &&
         (max_iterations <= 0 || stats_.iterations < max_iterations)) {
    ++stats_.iterations;
    std::uniform_real_distribution<double> coin(0, 1);
    bool improved = false;
    if (coin(rng_) < kSmoothingShare) {
      std::uniform_int_distribution<int> pick(0, static_cast<int>(n) - 1);
      improved = smooth_agent(table, pick(rng_));
    } else {
      improved = replan_neighbourhood(table, choose_neighbourhood(table), deadline);
    }
    if (!improved) continue;
    const int cost = cost_of(table, everyone);
    if (cost < best) {
      best = cost;
      ++stats_.improvements;
      on_improvement(best);
    }
  }
  return paths_of(table, n);
}

// Half the time the most delayed agent (drawn in proportion to delay) with the agents whose paths
// pass near it, half the time agents at random: congestion is local, but so are local optima.
std::vector<int> Refiner::choose_neighbourhood(const TrajectoryTable& table) {
  const int n = static_cast<int>(instance_.agents.size());
  const std::size_t size = std::min<std::size_t>(kNeighbourhood, n);
  std::vector<int> agents(n);
  std::iota(agents.begin(), agents.end(), 0);
  std::vector<double> delay(n);
  for (int i = 0; i < n; ++i) delay[i] = path_cost(table.path(i)) - lower_bounds_[i];
  const double total_delay = std::accumulate(delay.begin(), delay.end(), 0.0);
  if (total_delay > 0 && std::uniform_int_distribution<int>(0, 1)(rng_) == 0) {
    std::discrete_distribution<int> by_delay(delay.begin(), delay.end());
    return agents_near(by_delay(rng_), table, size);
  }
  std::shuffle(agents.begin(), agents.end(), rng_);
  agents.resize(size);
  return agents;
}

std::vector<int> Refiner::agents_near(int agent, const TrajectoryTable& table, std::size_t size) {
  // Closest approach to the agent's path over the steps both share.
  const Path& path = table.path(agent);
  std::vector<std::pair<double, int>> by_distance;
  for (int other = 0; other < static_cast<int>(instance_.agents.size()); ++other) {
    if (other == agent) continue;
    const Path& theirs = table.path(other);
    double closest = std::numeric_limits<double>::infinity();
    const std::size_t steps = std::max(path.size(), theirs.size());
    for (std::size_t t = 0; t < steps; ++t) {
      const Vec3& a = path[std::min(t, path.size() - 1)];
      const Vec3& b = theirs[std::min(t, theirs.size() - 1)];
      closest = std::min(closest, (a - b).squaredNorm());
    }
    by_distance.emplace_back(closest, other);
  }
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<int> agents{agent};
  for (const auto& [distance, other] : by_distance) {
    if (agents.size() >= size) break;
    agents.push_back(other);
  }
  return agents;
}

bool Refiner::replan_neighbourhood(TrajectoryTable& table, const std::vector<int>& agents,
                                   Clock::time_point deadline) {
  std::vector<Path> before;
  for (int agent : agents) before.push_back(table.path(agent));
  const int old_cost = cost_of(table, agents);
  for (int agent : agents) table.remove(agent);
  std::vector<int> order = agents;
  std::shuffle(order.begin(), order.end(), rng_);
  bool complete = true;
  int new_cost = 0;
  int bound_of_rest = 0;  // lower bounds of the agents still to replan
  for (int agent : order) bound_of_rest += lower_bounds_[agent];
  for (int agent : order) {
    bound_of_rest -= lower_bounds_[agent];
    SpaceTimeLimits limits;
    // Only an improvement is kept, so a path longer than what the old cost leaves over is useless;
    // bounding the depth keeps failing searches short.
    limits.max_steps = old_cost - 1 - new_cost - bound_of_rest;
    limits.max_expansions = 600;
    limits.deadline = deadline;
    if (limits.max_steps < lower_bounds_[agent]) {
      complete = false;
      break;
    }
    auto path =
        find_space_time_path(agent, table.before_start(agent), instance_.agents[agent].start,
                             instance_, successors_, table, limits);
    if (!path) {
      complete = false;
      break;
    }
    new_cost += path_cost(*path);
    table.insert(agent, trimmed(*path));
  }
  if (complete && new_cost < old_cost) return true;
  for (std::size_t k = 0; k < agents.size(); ++k) table.insert(agents[k], before[k]);
  return false;
}

std::optional<Path> Refiner::smoothed(const Path& path, double d) {
  // Keep the ends, drop inner points with a small probability, then walk the polyline in steps
  // of d: shortcuts across zigzags, and waits vanish where they were not needed.
  const std::size_t last = path.size() - 1;
  if (last < 2) return std::nullopt;
  std::bernoulli_distribution skip(kSkipProbability);
  Path kept{path.front()};
  for (std::size_t k = 1; k < last; ++k) {
    if (!skip(rng_) && path[k] != kept.back()) kept.push_back(path[k]);
  }
  if (path[last] != kept.back()) kept.push_back(path[last]);
  Path result{kept.front()};
  double carried = 0;  // distance walked along the current polyline piece toward the next sample
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    const Vec3 piece = kept[k + 1] - kept[k];
    const double length = piece.norm();
    double at = d - carried;
    for (; at < length; at += d) result.push_back(kept[k] + piece * (at / length));
    carried = length - (at - d);
  }
  if (result.back() != kept.back()) result.push_back(kept.back());
  return result;
}

bool Refiner::smooth_agent(TrajectoryTable& table, int agent) {
  const Path before = table.path(agent);
  const StepDynamics& dynamics = successors_.dynamics(agent);
  const ClearanceField& field = successors_.classes().field(agent);
  const auto candidate = smoothed(before, dynamics.step_length);
  if (!candidate || path_cost(*candidate) > path_cost(before)) return false;
  const Path& path = *candidate;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const bool last = k + 2 == path.size();
    const Vec3& previous = table.previous_on(agent, path, static_cast<int>(k));
    if ((path[k + 1] - path[k]).norm() > dynamics.step_length + 1e-12 ||
        !field.motion_valid(path[k], path[k + 1], last))
      return false;
    if (dynamics.limited() &&
        (!dynamics.feasible(previous, path[k], path[k + 1]) ||
         !steered_step_clear(previous, path[k], path[k + 1], dynamics, field)))
      return false;
  }
  const int end = static_cast<int>(path.size()) - 1;
  if (!dynamics.stoppable(table.previous_on(agent, path, end), path.back())) return false;
  table.remove(agent);
  bool free = true;
  for (std::size_t k = 0; free && k + 1 < path.size(); ++k) {
    const int t = static_cast<int>(k);
    free = table.move_free(agent, table.previous_on(agent, path, t), path[k], path[k + 1], t);
  }
  free = free && table.rest_free(agent, table.previous_on(agent, path, end), path.back(), end);
  table.insert(agent, free ? *candidate : before);
  return free && path_cost(*candidate) < path_cost(before);
}

}  // namespace lf::planner
