#include "planner/validator/dynamics_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "planner/validator/tolerances.hpp"

namespace lf::planner::validation {
namespace {

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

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

constexpr int kDepth = 24;

void check_accelerations(const Instance& instance, std::size_t agent, const std::vector<Vec3>& c,
                         const std::string& name, std::vector<Violation>& out) {
  const double dt = instance.step_duration;
  const double bound = instance.max_acceleration * dt * dt;
  for (std::size_t k = 0; k + 2 < c.size(); ++k) {
    const double change = second_difference(c, k).norm();
    if (change <= bound * (1 + 1e-6) + kExactTolerance) continue;
    out.push_back({instance.agents[agent].id, static_cast<int>(k),
                   name + ": at waypoint " + std::to_string(k) + " the velocity changes by " +
                       text(change / dt) + " m/s in one step, more than max_acceleration * " +
                       "step_duration = " + text(bound / dt)});
    return;  // one per agent: the rest usually follow from it
  }
}

void check_static(const Instance& instance, const StaticGeometry& geometry, std::size_t agent,
                  const std::vector<Vec3>& c, const std::string& name,
                  std::vector<Violation>& out) {
  const double r = instance.agent_radius;
  for (std::size_t k = 0; k + 2 < c.size(); ++k) {
    const double bend = second_difference(c, k).norm();
    if (bend <= 0) continue;  // straight: the waypoints' own segments were checked
    constexpr int kChords = 8;
    for (int i = k == 0 ? kChords / 2 : 0; i < kChords; ++i) {  // from the first waypoint on
      const double lo = static_cast<double>(i) / kChords, hi = lo + 1.0 / kChords;
      const double straying = bend * (hi - lo) * (hi - lo) / 8;
      if (geometry.segment_clear(curve_at(c, k, lo), curve_at(c, k, hi),
                                 r + straying - kClearanceTolerance))
        continue;
      // A chord grazes: settle it on points of the curve itself.
      bool touching = false;
      for (int j = 0; j <= 64 && !touching; ++j)
        touching = !geometry.point_clear(curve_at(c, k, lo + (hi - lo) * j / 64.0),
                                         r - kClearanceTolerance);
      if (!touching) continue;
      out.push_back({instance.agents[agent].id, static_cast<int>(k),
                     name + ": the flown curve through waypoint " + std::to_string(k) +
                         " comes within agent_radius of an obstacle"});
      return;
    }
  }
}

}  // namespace

void check_dynamics_parameters(const Instance& instance, std::vector<Violation>& out) {
  if (!std::isfinite(instance.max_acceleration) || instance.max_acceleration < 0) {
    out.push_back({"", -1,
                   "max_acceleration must be finite and not negative (got " +
                       text(instance.max_acceleration) + ")"});
    return;
  }
  if (instance.max_acceleration > 0 &&
      !(std::isfinite(instance.step_duration) && instance.step_duration > 0))
    out.push_back({"", -1, "step_duration must be positive with max_acceleration"});
  const double top_speed = instance.step_duration > 0
                               ? instance.travel_distance / instance.step_duration
                               : std::numeric_limits<double>::infinity();
  for (const AgentTask& agent : instance.agents) {
    if (!agent.velocity.allFinite()) {
      out.push_back({agent.id, -1, "agent " + agent.id + ": velocity must be finite"});
    } else if (agent.velocity.norm() > top_speed * (1 + 1e-9)) {
      out.push_back(
          {agent.id, -1,
           "agent " + agent.id + ": velocity " + text(agent.velocity.norm()) +
               " m/s is faster than travel_distance / step_duration = " + text(top_speed)});
    }
  }
}

void check_dynamics(const Instance& instance, const StaticGeometry& geometry,
                    const std::vector<Path>& paths, const std::vector<std::size_t>& usable,
                    const std::vector<std::string>& names, std::vector<Violation>& out) {
  if (!(instance.max_acceleration > 0) || usable.empty()) return;
  std::vector<std::vector<Vec3>> curves(paths.size());
  for (const std::size_t i : usable) {
    curves[i] = control_points(instance, instance.agents[i], paths[i]);
    check_accelerations(instance, i, curves[i], names[i], out);
    check_static(instance, geometry, i, curves[i], names[i], out);
  }
  const double min_gap = 2 * instance.agent_radius;
  // Pieces of two agents over the same interval; pairs that stay far apart are skipped by a
  // bound on how far a piece reaches from its middle control point.
  for (std::size_t a = 0; a < usable.size(); ++a) {
    for (std::size_t b = a + 1; b < usable.size(); ++b) {
      const auto& p = curves[usable[a]];
      const auto& q = curves[usable[b]];
      const std::size_t pieces = std::min(p.size(), q.size()) - 2;
      for (std::size_t k = 0; k < pieces; ++k) {
        const double reach = (p[k] - p[k + 1]).norm() + (p[k + 2] - p[k + 1]).norm() +
                             (q[k] - q[k + 1]).norm() + (q[k + 2] - q[k + 1]).norm();
        if ((p[k + 1] - q[k + 1]).norm() - reach >= min_gap) continue;
        const auto offset = [&](double u) -> Vec3 { return curve_at(p, k, u) - curve_at(q, k, u); };
        const double bend = (second_difference(p, k) - second_difference(q, k)).norm();
        // The plan is judged from its first waypoint's time on: half a step into piece 0.
        const double from = k == 0 ? 0.5 : 0.0;
        const double least = least_norm(offset, bend, from, 1, min_gap - kExactTolerance, kDepth);
        if (least >= min_gap - 1e-6) continue;
        out.push_back({instance.agents[usable[a]].id, static_cast<int>(k),
                       names[usable[a]] + " and " + names[usable[b]] + " come " + text(least) +
                           " m apart on their flown curves around waypoint " + std::to_string(k) +
                           ", closer than 2 * agent_radius = " + text(min_gap)});
        break;
      }
    }
  }
}

}  // namespace lf::planner::validation
