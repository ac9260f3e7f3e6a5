// validate_instance and validate_solution: LF's problem definition checked constraint by
// constraint, each violation worded to name the agent (or field) and the step it concerns.
#include "planner/validator/validator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planner/validator/agent_pairs.hpp"
#include "planner/validator/dynamics_checks.hpp"
#include "planner/validator/tolerances.hpp"
#include "planner/validator/wording.hpp"
#include "world/convex_minimum.hpp"
#include "world/segment_distance.hpp"

namespace lf::planner {
namespace {

using validation::kClearanceTolerance;
using validation::kExactTolerance;
using Violations = std::vector<Violation>;

constexpr const char* kAxisNames[] = {"x", "y", "z"};

using validation::agent_name;
using validation::format;
using validation::radius_label;
using validation::radius_words;
using validation::step_name;

void add(Violations& out, std::string agent, int step, std::string what) {
  out.push_back({std::move(agent), step, std::move(what)});
}

// ---- Parameters and shapes -------------------------------------------------------------------

void check_positive_finite(const char* field, double value, Violations& out) {
  if (!(std::isfinite(value) && value > 0))
    add(out, "", -1,
        std::string(field) + " must be a positive finite number (got " + format(value) + ")");
}

void check_workspace(const Workspace& workspace, Violations& out) {
  if (!workspace.min.allFinite() || !workspace.max.allFinite()) {
    add(out, "", -1, "workspace min and max must be finite");
    return;
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (workspace.min[axis] > workspace.max[axis])
      add(out, "", -1,
          std::string("workspace.min.") + kAxisNames[axis] + " " + format(workspace.min[axis]) +
              " is greater than workspace.max." + kAxisNames[axis] + " " +
              format(workspace.max[axis]));
  }
}

// A mixed fleet's own fields of one agent, each checked where the agent gives it.
void check_agent_fields(const Instance& instance, std::size_t agent, Violations& out) {
  const AgentTask& task = instance.agents[agent];
  const std::string name = agent_name(instance, agent);
  for (const auto& [field, value] :
       {std::pair{"radius", task.radius}, std::pair{"max_speed", task.max_speed}})
    if (value && !(std::isfinite(*value) && *value > 0))
      add(out, task.id, -1,
          name + ": " + field + " must be a positive finite number (got " + format(*value) + ")");
  const RobotKind kind = instance.kind_of(agent);
  if (kind == RobotKind::multirotor && instance.workspace.planar())
    add(out, task.id, -1,
        name + ": kind multirotor is not allowed in a planar workspace, which holds ground robots");
  if (kind == RobotKind::ground && task.height && task.start.allFinite() &&
      !(std::isfinite(*task.height) && *task.height > task.start.z()))
    add(out, task.id, -1,
        name + ": height " + format(*task.height) +
            " must be above its start's z = " + format(task.start.z()));
}

// The numbers every other check depends on.
Violations parameter_violations(const Instance& instance) {
  Violations out;
  check_positive_finite("agent_radius", instance.agent_radius, out);
  check_positive_finite("target_radius", instance.target_radius, out);
  check_positive_finite("travel_distance", instance.travel_distance, out);
  check_workspace(instance.workspace, out);
  for (std::size_t i = 0; i < instance.agents.size(); ++i) check_agent_fields(instance, i, out);
  validation::check_dynamics_parameters(instance, out);
  return out;
}

// Empty when the obstacle is a well-formed solid, else what is wrong with it.
std::string shape_problem(const SphereObstacle& sphere) {
  if (!sphere.center.allFinite() || !std::isfinite(sphere.radius)) return "has non-finite numbers";
  return sphere.radius < 0 ? "radius is negative" : "";
}

std::string shape_problem(const CylinderObstacle& cylinder) {
  if (!cylinder.center.allFinite() || !std::isfinite(cylinder.radius) ||
      !std::isfinite(cylinder.z_min) || !std::isfinite(cylinder.z_max))
    return "has non-finite numbers";
  if (cylinder.radius < 0) return "radius is negative";
  return cylinder.z_min > cylinder.z_max ? "z_min is greater than z_max" : "";
}

std::string shape_problem(const BoxObstacle& box) {
  if (!box.min.allFinite() || !box.max.allFinite()) return "has non-finite numbers";
  for (int axis = 0; axis < 3; ++axis) {
    if (box.min[axis] > box.max[axis])
      return std::string("min.") + kAxisNames[axis] + " is greater than max." + kAxisNames[axis];
  }
  return "";
}

std::string obstacle_name(const Instance& instance, std::size_t index) {
  return "obstacles[" + std::to_string(index) + "] (" +
         world::validation::kind_name(instance.obstacles[index]) + ")";
}

void check_obstacle_shapes(const Instance& instance, Violations& out) {
  for (std::size_t i = 0; i < instance.obstacles.size(); ++i) {
    const std::string problem =
        std::visit([](const auto& shape) { return shape_problem(shape); }, instance.obstacles[i]);
    if (!problem.empty()) add(out, "", -1, obstacle_name(instance, i) + ": " + problem);
  }
}

void check_agent_ids(const Instance& instance, Violations& out) {
  std::unordered_map<std::string, std::size_t> first_use;
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const std::string& id = instance.agents[i].id;
    if (id.empty()) {
      add(out, "", -1, "agents[" + std::to_string(i) + "]: id is empty");
      continue;
    }
    const auto [it, inserted] = first_use.emplace(id, i);
    if (!inserted)
      add(out, id, -1,
          "agent " + id + ": id is used by both agents[" + std::to_string(it->second) +
              "] and agents[" + std::to_string(i) + "]");
  }
}

// ---- Positions -------------------------------------------------------------------------------

// The axes the workspace bounds an agent's body in: x and y for ground robots (which all of a
// planar workspace's robots are), all three for multirotors.
int bounded_axes(const Instance& instance, std::size_t agent) {
  return instance.kind_of(agent) == RobotKind::ground ? 2 : 3;
}

// Why the agent's body at p is not inside the workspace, or nothing when it is.
std::optional<std::string> workspace_problem(const Instance& instance, std::size_t agent,
                                             const Vec3& p) {
  const Workspace& workspace = instance.workspace;
  if (workspace.planar() && std::abs(p.z() - workspace.min.z()) > kExactTolerance)
    return "z = " + format(p.z()) + " is off the workspace plane z = " + format(workspace.min.z());
  const double plane = instance.agents[agent].start.z();
  const bool ground = instance.kind_of(agent) == RobotKind::ground;
  if (ground && !workspace.planar() && std::abs(p.z() - plane) > kExactTolerance)
    return "z = " + format(p.z()) + " is off its start's plane z = " + format(plane) +
           ", where a ground robot stays";
  const double radius = instance.radius_of(agent);
  for (int axis = 0; axis < bounded_axes(instance, agent); ++axis) {
    const double low = workspace.min[axis] + radius;
    const double high = workspace.max[axis] - radius;
    if (!(p[axis] >= low - kExactTolerance && p[axis] <= high + kExactTolerance))
      return std::string(kAxisNames[axis]) + " = " + format(p[axis]) + " is outside [" +
             format(low) + ", " + format(high) + "], the workspace shrunk by " +
             radius_label(instance, agent);
  }
  if (ground && !(p.z() >= workspace.min.z() - kExactTolerance &&
                  p.z() <= workspace.max.z() + kExactTolerance))
    return "z = " + format(p.z()) + " is outside the workspace's z range [" +
           format(workspace.min.z()) + ", " + format(workspace.max.z()) + "]";
  return std::nullopt;
}

// An agent's own radius too large for the workspace: no start or goal of it can be inside.
bool radius_fits(const Instance& instance, std::size_t agent, Violations& out) {
  const double radius = instance.radius_of(agent);
  if (radius == instance.agent_radius) return true;  // a uniform fleet's starts tell
  const Workspace& workspace = instance.workspace;
  for (int axis = 0; axis < bounded_axes(instance, agent); ++axis) {
    const double extent = workspace.max[axis] - workspace.min[axis];
    if (2 * radius <= extent + kExactTolerance) continue;
    add(out, instance.agents[agent].id, -1,
        agent_name(instance, agent) + ": radius " + format(radius) +
            " does not fit the workspace: 2 * radius = " + format(2 * radius) +
            " is more than its " + kAxisNames[axis] + " extent " + format(extent));
    return false;
  }
  return true;
}

// Completes "<something> ..." for a point or segment that StaticGeometry found too close to an
// obstacle: names the nearest primitive when it is the culprit, else the OctoMap.
std::string obstacle_contact(const Instance& instance, std::size_t agent, const Vec3& a,
                             const Vec3& b) {
  const double radius = instance.radius_of(agent);
  std::optional<std::size_t> nearest;
  double nearest_distance = 0;
  for (std::size_t i = 0; i < instance.obstacles.size(); ++i) {
    const double distance = world::validation::segment_distance(instance.obstacles[i], a, b);
    if (!nearest || distance < nearest_distance) {
      nearest = i;
      nearest_distance = distance;
    }
  }
  if (nearest && nearest_distance < radius - kClearanceTolerance)
    return "is " + format(nearest_distance) + " m from " + obstacle_name(instance, *nearest) +
           ", closer than " + radius_words(instance, agent);
  return "is closer than " + radius_words(instance, agent) + " to an occupied OctoMap voxel";
}

// ---- Instance --------------------------------------------------------------------------------

// `fits`: the agent's radius fits the workspace, else its position there is not judged again.
void check_endpoint(const Instance& instance, const AgentGeometry& geometry, std::size_t agent,
                    const char* which, const Vec3& p, bool fits, Violations& out) {
  const std::string& id = instance.agents[agent].id;
  const std::string subject = agent_name(instance, agent) + ": " + which + " " + format(p);
  if (!p.allFinite()) {
    add(out, id, -1, subject + " is not finite");
    return;
  }
  const auto problem = fits ? workspace_problem(instance, agent, p) : std::nullopt;
  if (problem) add(out, id, -1, subject + " is outside the workspace: " + *problem);
  if (!geometry.of(agent).point_clear(p, instance.radius_of(agent)))
    add(out, id, -1, subject + " " + obstacle_contact(instance, agent, p, p));
}

// ---- Solution --------------------------------------------------------------------------------

void check_path_ends(const Instance& instance, std::size_t agent, const Path& path,
                     SolutionScope scope, Violations& out) {
  const AgentTask& task = instance.agents[agent];
  const std::string name = agent_name(instance, agent);
  if ((path.front() - task.start).norm() > kExactTolerance)
    add(out, task.id, 0,
        name + ": path starts at " + format(path.front()) + " instead of its start " +
            format(task.start));
  const double miss = (path.back() - task.goal).norm();
  if (scope == SolutionScope::complete && miss > instance.target_radius + kExactTolerance)
    add(out, task.id, static_cast<int>(path.size() - 1),
        name + ": path ends " + format(miss) + " m from its goal " + format(task.goal) +
            ", farther than target_radius " + format(instance.target_radius));
}

void check_path_points(const Instance& instance, std::size_t agent, const Path& path,
                       Violations& out) {
  const std::string& id = instance.agents[agent].id;
  for (std::size_t k = 0; k < path.size(); ++k) {
    // The workspace is convex: endpoints inside keep the whole segment inside.
    if (const auto problem = workspace_problem(instance, agent, path[k]))
      add(out, id, static_cast<int>(k),
          agent_name(instance, agent) + ": point " + std::to_string(k) + " " + format(path[k]) +
              " leaves the workspace: " + *problem);
  }
}

void check_path_segments(const Instance& instance, const AgentGeometry& geometry, std::size_t agent,
                         const Path& path, Violations& out) {
  const std::string& id = instance.agents[agent].id;
  const std::string name = agent_name(instance, agent);
  const double radius = instance.radius_of(agent);
  const double step = instance.step_of(agent);
  const std::string longest = step == instance.travel_distance
                                  ? "travel_distance " + format(step)
                                  : "its max_speed * step_duration = " + format(step);
  if (path.size() == 1 && !geometry.of(agent).point_clear(path[0], radius))
    add(out, id, 0, name + ": point 0 " + obstacle_contact(instance, agent, path[0], path[0]));
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec3& a = path[k];
    const Vec3& b = path[k + 1];
    const double length = (b - a).norm();
    if (length > step + kExactTolerance)
      add(out, id, static_cast<int>(k),
          name + ": " + step_name(k) + " is " + format(length) + " m long, longer than " + longest);
    if (!geometry.of(agent).segment_clear(a, b, radius))
      add(out, id, static_cast<int>(k),
          name + ": segment of " + step_name(k) + " " + obstacle_contact(instance, agent, a, b));
  }
}

// Checks one agent's path on its own; false when it is unusable for the pairwise check.
bool check_path(const Instance& instance, const AgentGeometry& geometry, std::size_t agent,
                const std::vector<Path>& paths, SolutionScope scope, Violations& out) {
  const Path& path = paths[agent];
  const std::string& id = instance.agents[agent].id;
  const std::string name = agent_name(instance, agent);
  if (path.empty()) {
    add(out, id, -1, name + ": path is empty");
    return false;
  }
  const auto bad =
      std::find_if(path.begin(), path.end(), [](const Vec3& p) { return !p.allFinite(); });
  if (bad != path.end()) {
    const auto k = bad - path.begin();
    add(out, id, static_cast<int>(k),
        name + ": path point " + std::to_string(k) + " is not finite " + format(*bad));
    return false;
  }
  if (path.size() != paths.front().size())
    add(out, id, -1,
        name + ": path has " + std::to_string(path.size()) + " points but " +
            agent_name(instance, 0) + "'s has " + std::to_string(paths.front().size()) +
            "; all paths must have equal length");
  check_path_ends(instance, agent, path, scope, out);
  check_path_points(instance, agent, path, out);
  check_path_segments(instance, geometry, agent, path, out);
  return true;
}

// A moving obstacle as the problem defines it: constant velocity for prediction_horizon seconds
// (or until it stops, still from then on), not predicted after; its radius is MovingObstacle::
// predicted_radius at each instant (growing with uncertainty, a robot's cut recovering).
struct MovingCentre {
  Vec3 centre, velocity;
  double radius;
  bool cylinder;
  double stop;
};

MovingCentre moving_centre(const MovingObstacle& moving) {
  const double stop = std::max(0.0, moving.stops_after);
  if (const auto* sphere = std::get_if<SphereObstacle>(&moving.shape))
    return {sphere->center, moving.velocity, sphere->radius, false, stop};
  const auto& cylinder = std::get<CylinderObstacle>(moving.shape);
  return {Vec3(cylinder.center.x(), cylinder.center.y(), 0),
          Vec3(moving.velocity.x(), moving.velocity.y(), 0), cylinder.radius, true, stop};
}

// The least of distance - (agent radius + obstacle radius) over [t0, t1], agent p0 -> p1. The
// distance is convex in time on each piece where the centre moves linearly (the norm of an affine
// offset) and the radius piecewise linear with at most one kink (where the cut has recovered), so
// each piece between the kink and the stop is convex: golden-section search finds its minimum (an
// independent method from the planner's closed form).
double least_gap(const MovingObstacle& moving, const MovingCentre& obstacle, double agent_radius,
                 double deficit, const Vec3& p0, const Vec3& p1, double t0, double t1) {
  const auto gap = [&](double t) {
    const double alpha = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
    Vec3 offset =
        p0 + alpha * (p1 - p0) - (obstacle.centre + obstacle.velocity * std::min(t, obstacle.stop));
    if (obstacle.cylinder) offset.z() = 0;
    return offset.norm() - agent_radius - moving.predicted_radius(obstacle.radius, t, deficit);
  };
  const auto piece_minimum = [&](double a, double b) { return world::convex_minimum(gap, a, b); };
  const double recovery = std::max(0.0, moving.deficit_recovery);
  const double kink = deficit > 0 && recovery > 0 ? deficit / recovery : t0;
  std::vector<double> breaks{t0, t1};
  for (const double t : {kink, obstacle.stop})
    if (t > t0 && t < t1) breaks.push_back(t);
  std::sort(breaks.begin(), breaks.end());
  double least = std::min(gap(t0), gap(t1));
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
    least = std::min(least, piece_minimum(breaks[i], breaks[i + 1]));
  return least;
}

// True when the agent's step p0 -> p1 (step k) keeps clear of the moving obstacle.
bool clear_of_moving(const Instance& instance, const MovingObstacle& moving, std::size_t agent,
                     std::size_t k, double deficit, const Vec3& p0, const Vec3& p1) {
  const double r = instance.radius_of(agent);
  if (const auto* cylinder = std::get_if<CylinderObstacle>(&moving.shape)) {
    if (std::max(p0.z(), p1.z()) < cylinder->z_min - r ||
        std::min(p0.z(), p1.z()) > cylinder->z_max + r)
      return true;
  }
  const double horizon = std::max(0.0, std::min(instance.prediction_horizon, moving.horizon));
  const double t0 = k * instance.step_duration;
  if (t0 >= horizon) return true;
  const double t1 = std::min((k + 1) * instance.step_duration, horizon);
  // Where the step is when the prediction ends (the step's end when it ends later).
  const Vec3 end = p0 + (p1 - p0) * ((t1 - t0) / instance.step_duration);
  return least_gap(moving, moving_centre(moving), r, deficit, p0, end, t0, t1) >=
         -kClearanceTolerance;
}

// Every step that starts within the prediction horizon, resting at the end included (a prefix
// promises nothing after its end: the next plan takes over).
void check_moving_obstacles(const Instance& instance, const std::vector<Path>& paths,
                            const std::vector<std::size_t>& agents, SolutionScope scope,
                            Violations& out) {
  if (instance.moving_obstacles.empty() || instance.step_duration <= 0) return;
  const auto horizon_steps = static_cast<std::size_t>(
      std::ceil(std::max(0.0, instance.prediction_horizon) / instance.step_duration));
  for (std::size_t agent : agents) {
    const Path& path = paths[agent];
    const std::size_t steps =
        scope == SolutionScope::complete ? horizon_steps : std::min(horizon_steps, path.size() - 1);
    for (const auto& moving : instance.moving_obstacles) {
      const double deficit = moving.deficit_of(instance.agents[agent].id);
      for (std::size_t k = 0; k < steps; ++k) {
        const Vec3& p0 = path[std::min(k, path.size() - 1)];
        const Vec3& p1 = path[std::min(k + 1, path.size() - 1)];
        if (clear_of_moving(instance, moving, agent, k, deficit, p0, p1)) continue;
        add(out, instance.agents[agent].id, static_cast<int>(k),
            agent_name(instance, agent) + ": " + step_name(k) + " comes within " +
                radius_label(instance, agent) + " of moving obstacle '" + moving.id + "'");
        break;
      }
    }
  }
}

}  // namespace

std::string ValidationReport::summary() const {
  constexpr std::size_t kShown = 5;
  if (violations.empty()) return "valid";
  std::string text;
  for (std::size_t i = 0; i < std::min(kShown, violations.size()); ++i) {
    if (i > 0) text += '\n';
    text += violations[i].what;
  }
  if (violations.size() > kShown)
    text += "\n... and " + std::to_string(violations.size() - kShown) + " more";
  return text;
}

ValidationReport validate_instance(const Instance& instance) {
  ValidationReport report;
  Violations& out = report.violations;
  out = parameter_violations(instance);
  check_obstacle_shapes(instance, out);
  const bool geometry_checkable = out.empty();  // distances mean nothing with bad numbers
  check_agent_ids(instance, out);
  if (!geometry_checkable) return report;
  const AgentGeometry geometry(instance);
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const bool fits = radius_fits(instance, i, out);
    check_endpoint(instance, geometry, i, "start", instance.agents[i].start, fits, out);
    check_endpoint(instance, geometry, i, "goal", instance.agents[i].goal, fits, out);
  }
  validation::check_spacing(instance, "starts", &AgentTask::start, out);
  validation::check_spacing(instance, "goals", &AgentTask::goal, out);
  return report;
}

ValidationReport validate_solution(const Instance& instance, const std::vector<Path>& paths,
                                   SolutionScope scope) {
  ValidationReport report;
  Violations& out = report.violations;
  out = parameter_violations(instance);
  if (!out.empty()) return report;  // no constraint can be judged without these
  if (paths.size() != instance.agents.size()) {
    add(out, "", -1,
        "solution has " + std::to_string(paths.size()) + " paths for " +
            std::to_string(instance.agents.size()) + " agents");
    return report;
  }
  const AgentGeometry geometry(instance);
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (check_path(instance, geometry, i, paths, scope, out)) usable.push_back(i);
  }
  validation::check_agent_pairs(instance, paths, usable, out);
  check_moving_obstacles(instance, paths, usable, scope, out);
  validation::check_dynamics(instance, geometry, paths, usable, out);
  return report;
}

}  // namespace lf::planner
