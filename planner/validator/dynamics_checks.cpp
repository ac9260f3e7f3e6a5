#include "planner/validator/dynamics_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "planner/step_dynamics.hpp"
#include "planner/validator/agent_pairs.hpp"
#include "planner/validator/tolerances.hpp"
#include "planner/validator/wording.hpp"

namespace lf::planner::validation {
namespace {

// Control points of an agent's curve: the waypoints with the one before the start (from the
// start velocity) and one more rest at the end.
std::vector<Vec3> control_points(const Instance& instance, const AgentTask& agent,
                                 const Path& path) {
  std::vector<Vec3> points;
  points.reserve(path.size() + 2);
  points.push_back(path.front() - agent.velocity * instance.step_duration);
  points.insert(points.end(), path.begin(), path.end());
  points.push_back(path.back());
  return points;
}

// Piece k of a curve (control points k, k+1, k+2) at u in [0, 1], as a quadratic in u.
Vec3 curve_at(const std::vector<Vec3>& c, std::size_t k, double u) {
  const Vec3 m0 = 0.5 * (c[k] + c[k + 1]);
  const Vec3 m1 = 0.5 * (c[k + 1] + c[k + 2]);
  return (1 - u) * (1 - u) * m0 + 2 * u * (1 - u) * c[k + 1] + u * u * m1;
}

Vec3 second_difference(const std::vector<Vec3>& c, std::size_t k) {
  return c[k] - 2 * c[k + 1] + c[k + 2];
}

double point_to_chord(const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp(-a.dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab).norm();
}

// Least |offset(u)| over [lo, hi] for a quadratic offset curve with second derivative of norm
// `bend` (per u^2), down to tolerance: the chord strays at most bend (hi - lo)^2 / 8 from it.
template <class Offset>
double least_norm(const Offset& offset, double bend, double lo, double hi, double threshold,
                  int depth) {
  const Vec3 a = offset(lo);
  const Vec3 b = offset(hi);
  const double sampled = std::min(a.norm(), b.norm());
  const double bound = point_to_chord(a, b) - bend * (hi - lo) * (hi - lo) / 8;
  if (bound >= threshold || sampled < threshold || depth == 0) return std::min(sampled, bound);
  const double mid = 0.5 * (lo + hi);
  return std::min(least_norm(offset, bend, lo, mid, threshold, depth - 1),
                  least_norm(offset, bend, mid, hi, threshold, depth - 1));
}

// Some agent's kind has a positive acceleration limit: the whole fleet's plans are flown as curves.
bool fleet_limited(const Instance& instance) {
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    if (max_acceleration_of(instance, instance.kind_of(i)) > 0) return true;
  return false;
}

constexpr int kDepth = 24;

// The agent's kind's bound on each change of velocity; none for a kinematic kind (limit 0).
void check_accelerations(const Instance& instance, std::size_t agent, const std::vector<Vec3>& c,
                         std::vector<Violation>& out) {
  const double dt = instance.step_duration;
  const RobotKind kind = instance.kind_of(agent);
  const double limit = max_acceleration_of(instance, kind);
  if (!(limit > 0)) return;
  const double bound = limit * dt * dt;
  const std::string limit_name = limit == instance.max_acceleration
                                     ? std::string("max_acceleration")
                                     : std::string("max_acceleration.") + world::to_string(kind);
  for (std::size_t k = 0; k + 2 < c.size(); ++k) {
    const double change = second_difference(c, k).norm();
    if (change <= bound * (1 + 1e-6) + kExactTolerance) continue;
    out.push_back({instance.agents[agent].id, static_cast<int>(k),
                   agent_name(instance, agent) + ": at waypoint " + std::to_string(k) +
                       " the velocity changes by " + format(change / dt) +
                       " m/s in one step, more than " + limit_name +
                       " * step_duration = " + format(bound / dt)});
    return;  // one per agent: the rest usually follow from it
  }
}

void check_static(const Instance& instance, const AgentGeometry& geometry, std::size_t agent,
                  const std::vector<Vec3>& c, std::vector<Violation>& out) {
  const double r = instance.radius_of(agent);
  for (std::size_t k = 0; k + 2 < c.size(); ++k) {
    const double bend = second_difference(c, k).norm();
    if (bend <= 0) continue;  // straight: the waypoints' own segments were checked
    constexpr int kChords = 8;
    for (int i = k == 0 ? kChords / 2 : 0; i < kChords; ++i) {  // from the first waypoint on
      const double lo = static_cast<double>(i) / kChords, hi = lo + 1.0 / kChords;
      const double straying = bend * (hi - lo) * (hi - lo) / 8;
      if (geometry.of(agent).segment_clear(curve_at(c, k, lo), curve_at(c, k, hi),
                                           r + straying - kClearanceTolerance))
        continue;
      // A chord grazes: settle it on points of the curve itself.
      bool touching = false;
      for (int j = 0; j <= 64 && !touching; ++j)
        touching = !geometry.of(agent).point_clear(curve_at(c, k, lo + (hi - lo) * j / 64.0),
                                                   r - kClearanceTolerance);
      if (!touching) continue;
      out.push_back({instance.agents[agent].id, static_cast<int>(k),
                     agent_name(instance, agent) + ": the flown curve through waypoint " +
                         std::to_string(k) + " comes within " + radius_label(instance, agent) +
                         " of an obstacle"});
      return;
    }
  }
}

// The pair's flown pieces around waypoint k (from the waypoint's time on for k = 0) keep their
// bodies apart; else the message saying how close they come.
std::optional<std::string> pieces_problem(const Instance& instance, std::size_t i, std::size_t j,
                                          const std::vector<Vec3>& p, const std::vector<Vec3>& q,
                                          std::size_t k) {
  const auto piece = [k](const std::vector<Vec3>& c) {
    const world::ReferencePiece whole{c[k], c[k + 1], c[k + 2]};
    return k == 0 ? whole.later_half() : whole;
  };
  if (world::bodies_pieces_apart(instance.body_of(i), piece(p), instance.body_of(j), piece(q),
                                 -1e-6))
    return std::nullopt;
  const bool level = measured_flat(instance, i, j);
  const auto at = [level](const Vec3& v) { return level ? Vec3(v.x(), v.y(), 0) : v; };
  const auto offset = [&](double u) -> Vec3 { return at(curve_at(p, k, u) - curve_at(q, k, u)); };
  const double bend = at(second_difference(p, k) - second_difference(q, k)).norm();
  const double reach = instance.radius_of(i) + instance.radius_of(j);
  const double least =
      least_norm(offset, bend, k == 0 ? 0.5 : 0.0, 1, reach - kExactTolerance, kDepth);
  return agent_name(instance, i) + " and " + agent_name(instance, j) + " come " +
         apart_words(instance, i, j, least) + " on their flown curves around waypoint " +
         std::to_string(k) + ", " + limit_words(instance, i, j);
}

// Flown curves of every pair over the intervals they share; pieces that stay farther apart than
// their bodies reach (by a bound on how far a piece strays from its middle control point, measured
// horizontally unless both fly) are skipped.
void check_curve_pairs(const Instance& instance, const std::vector<std::vector<Vec3>>& curves,
                       const std::vector<std::size_t>& usable, std::vector<Violation>& out) {
  for (std::size_t a = 0; a < usable.size(); ++a) {
    for (std::size_t b = a + 1; b < usable.size(); ++b) {
      const std::size_t i = usable[a], j = usable[b];
      const auto& p = curves[i];
      const auto& q = curves[j];
      const double gap = instance.radius_of(i) + instance.radius_of(j);
      const bool level = measured_flat(instance, i, j);
      const std::size_t pieces = std::min(p.size(), q.size()) - 2;
      for (std::size_t k = 0; k < pieces; ++k) {
        const double reach = (p[k] - p[k + 1]).norm() + (p[k + 2] - p[k + 1]).norm() +
                             (q[k] - q[k + 1]).norm() + (q[k + 2] - q[k + 1]).norm();
        Vec3 middle = p[k + 1] - q[k + 1];
        if (level) middle.z() = 0;
        if (middle.norm() - reach >= gap) continue;
        const auto problem = pieces_problem(instance, i, j, p, q, k);
        if (!problem) continue;
        out.push_back({instance.agents[i].id, static_cast<int>(k), *problem});
        break;
      }
    }
  }
}

}  // namespace

void check_dynamics_parameters(const Instance& instance, std::vector<Violation>& out) {
  const auto valid = [&](const std::string& field, double value) {
    if (std::isfinite(value) && value >= 0) return true;
    out.push_back({"", -1, field + " must be finite and not negative (got " + format(value) + ")"});
    return false;
  };
  bool limits_valid = valid("max_acceleration", instance.max_acceleration);
  for (const RobotKind kind : {RobotKind::multirotor, RobotKind::ground}) {
    const auto& own = kind == RobotKind::ground ? instance.ground_max_acceleration
                                                : instance.multirotor_max_acceleration;
    if (own)
      limits_valid =
          valid(std::string("max_acceleration.") + world::to_string(kind), *own) && limits_valid;
  }
  if (!limits_valid) return;
  if ((instance.max_acceleration > 0 || fleet_limited(instance)) &&
      !(std::isfinite(instance.step_duration) && instance.step_duration > 0))
    out.push_back({"", -1, "step_duration must be positive with max_acceleration"});
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const AgentTask& agent = instance.agents[i];
    const double step = instance.step_of(i);
    const double top_speed = instance.step_duration > 0 ? step / instance.step_duration
                                                        : std::numeric_limits<double>::infinity();
    const std::string top_name =
        step == instance.travel_distance ? "travel_distance / step_duration" : "its max_speed";
    if (!agent.velocity.allFinite()) {
      out.push_back({agent.id, -1, agent_name(instance, i) + ": velocity must be finite"});
    } else if (agent.velocity.norm() > top_speed * (1 + 1e-9)) {
      out.push_back({agent.id, -1,
                     agent_name(instance, i) + ": velocity " + format(agent.velocity.norm()) +
                         " m/s is faster than " + top_name + " = " + format(top_speed)});
    }
  }
}

void check_dynamics(const Instance& instance, const AgentGeometry& geometry,
                    const std::vector<Path>& paths, const std::vector<std::size_t>& usable,
                    std::vector<Violation>& out) {
  if (!fleet_limited(instance) || usable.empty()) return;
  std::vector<std::vector<Vec3>> curves(paths.size());
  for (const std::size_t i : usable) {
    curves[i] = control_points(instance, instance.agents[i], paths[i]);
    check_accelerations(instance, i, curves[i], out);
    check_static(instance, geometry, i, curves[i], out);
  }
  check_curve_pairs(instance, curves, usable, out);
}

}  // namespace lf::planner::validation
