#include "planner/motion_primitives.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

namespace lf::planner {

MotionPrimitives::MotionPrimitives(const Roadmap& roadmap, const ClearanceField& field,
                                   double travel_distance)
    : roadmap_(roadmap), field_(field), step_(travel_distance) {}

void MotionPrimitives::gather(CostToGo& cost_to_go, const Vec3& p, double radius,
                              std::vector<Nearby>& out) const {
  out.clear();
  roadmap_.index().for_each_within(p, radius, [&](std::uint32_t v, double) {
    const float cost = cost_to_go.at(v);
    if (cost != CostToGo::kUnreachable) out.push_back({roadmap_.vertex(v), cost, 0});
  });
  // The goal is a vertex of the agent's own roadmap, at cost zero.
  if ((cost_to_go.goal() - p).norm() < radius) out.push_back({cost_to_go.goal(), 0.0f, 0});
}

Vec3 MotionPrimitives::descent_from(const std::vector<Nearby>& nearby, const Vec3& p, double radius,
                                    const Vec3& goal) const {
  // The paper's formula: norm(sum (phi(v) - mean phi) (v - p)) points uphill; we step downhill.
  const bool open = open_around(p, radius);
  double mean = 0;
  int count = 0;
  std::vector<const Nearby*> seen;
  for (const auto& n : nearby) {
    if ((n.position - p).norm() < radius && in_sight(p, n.position, open)) {
      mean += n.cost, ++count;
      seen.push_back(&n);
    }
  }
  Vec3 uphill = Vec3::Zero();
  if (count > 0) {
    mean /= count;
    for (const Nearby* n : seen) uphill += (n->cost - mean) * (n->position - p);
  }
  const bool planar = field_.planar();
  if (planar) uphill.z() = 0;
  if (uphill.norm() > 1e-9) return -uphill.normalized();
  Vec3 toward_goal = goal - p;
  if (planar) toward_goal.z() = 0;
  if (toward_goal.norm() > 1e-9) return toward_goal.normalized();
  return Vec3::UnitX();
}

double MotionPrimitives::estimate_from(std::vector<Nearby>& nearby, const Vec3& q,
                                       double radius) const {
  // The cheapest route through a vertex in sight. Sight is checked cheapest first, and the first
  // vertex in sight nearly always is the cheapest, so select rather than sort.
  const bool open = open_around(q, radius);
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double best = kNone;
  for (auto& n : nearby) {
    const double distance = (n.position - q).norm();
    n.through = distance < radius ? n.cost + distance : kNone;
    best = std::min(best, n.through);
  }
  if (open) return best;
  for (std::size_t tries = 0; tries < nearby.size(); ++tries) {
    auto cheapest =
        std::min_element(nearby.begin(), nearby.end(),
                         [](const auto& a, const auto& b) { return a.through < b.through; });
    if (std::isinf(cheapest->through)) break;
    if (in_sight(q, cheapest->position, false)) return cheapest->through;
    cheapest->through = kNone;
  }
  return kNone;
}

double MotionPrimitives::estimate(CostToGo& cost_to_go, const Vec3& p) const {
  std::vector<Nearby> nearby;
  gather(cost_to_go, p, cost_to_go.neighbourhood_radius(), nearby);
  return estimate_from(nearby, p, cost_to_go.neighbourhood_radius());
}

Vec3 MotionPrimitives::descent(CostToGo& cost_to_go, const Vec3& p) const {
  std::vector<Nearby> nearby;
  gather(cost_to_go, p, cost_to_go.neighbourhood_radius(), nearby);
  return descent_from(nearby, p, cost_to_go.neighbourhood_radius(), cost_to_go.goal());
}

std::optional<Vec3> MotionPrimitives::slide(const Vec3& p, const Vec3& q) const {
  // Agents against a wall or an obstacle slide along it instead of stopping dead: project onto the
  // workspace, then push out of an obstacle's clearance, and keep the step within d.
  Vec3 target = field_.clamp_to_workspace(q);
  const double needed = field_.agent_radius() + 2 * field_.endpoint_margin();
  const double clearance = field_.exact_clearance(target);
  if (clearance < needed && clearance > 0) {
    target = field_.clamp_to_workspace(target +
                                       (needed - clearance) * field_.clearance_gradient(target));
    const Vec3 step = target - p;
    if (step.norm() > step_) target = p + step * (step_ / step.norm());
  }
  if ((target - p).norm() < 1e-9) return std::nullopt;
  return target;
}

std::vector<Candidate> MotionPrimitives::successors(CostToGo& cost_to_go, const Vec3& p) const {
  const double radius = cost_to_go.neighbourhood_radius();
  std::vector<Nearby> nearby;
  // One search covers N(q) for every candidate q, which lies within d of p.
  gather(cost_to_go, p, radius + step_, nearby);
  const bool planar = field_.planar();
  const Vec3 forward = descent_from(nearby, p, radius, cost_to_go.goal());
  // R maps e_x onto the descent; e_y stays horizontal so +-z keeps meaning up and down.
  Vec3 side = Vec3::UnitZ().cross(forward);
  if (side.norm() < 1e-6) side = Vec3::UnitY();
  side.normalize();
  const Vec3 up = forward.cross(side);

  std::vector<Vec3> positions{p};
  const std::array<Vec3, 3> axes{forward, side, up};
  for (int axis = 0; axis < (planar ? 2 : 3); ++axis) {
    positions.push_back(p + step_ * axes[axis]);
    positions.push_back(p - step_ * axes[axis]);
  }
  const double to_goal = (cost_to_go.goal() - p).norm();
  if (to_goal > 0 && to_goal <= step_) positions.push_back(cost_to_go.goal());

  std::vector<Candidate> result;
  result.reserve(positions.size());
  const double here = estimate_from(nearby, p, radius);
  result.push_back({p, here});  // staying is always valid
  for (std::size_t i = 1; i < positions.size(); ++i) {
    const bool is_goal = i + 1 == positions.size() && positions[i] == cost_to_go.goal();
    const auto q = is_goal ? std::optional<Vec3>(positions[i]) : slide(p, positions[i]);
    if (!q || !field_.motion_valid(p, *q, is_goal)) continue;
    const double estimate = estimate_from(nearby, *q, radius);
    // Never step into a pocket the roadmap cannot lead out of (unless already in one).
    if (std::isinf(estimate) && !std::isinf(here)) continue;
    const bool repeated = std::any_of(result.begin(), result.end(), [&](const Candidate& c) {
      return (c.position - *q).squaredNorm() < 1e-12;
    });
    if (!repeated) result.push_back({*q, estimate});
  }
  std::stable_sort(result.begin(), result.end(), [](const Candidate& a, const Candidate& b) {
    return a.cost_to_go < b.cost_to_go;
  });
  return result;
}

std::vector<Candidate> MotionPrimitives::escapes(CostToGo& cost_to_go, const Vec3& p) const {
  const double radius = cost_to_go.neighbourhood_radius();
  std::vector<Nearby> nearby;
  gather(cost_to_go, p, radius + step_, nearby);
  std::vector<Vec3> directions;
  constexpr int kFan = 12;
  for (int k = 0; k < kFan; ++k) {
    const double angle = 2 * std::numbers::pi * k / kFan;
    directions.emplace_back(std::cos(angle), std::sin(angle), 0);
  }
  if (!field_.planar()) {
    for (int k = 0; k < kFan; k += 2) {
      for (const double vertical : {1.0, -1.0})
        directions.push_back((directions[k] + vertical * Vec3::UnitZ()).normalized());
    }
  }
  const bool stuck_here = std::isinf(estimate_from(nearby, p, radius));
  std::vector<Candidate> result;
  for (const double length : {step_, step_ / 2}) {
    for (const Vec3& direction : directions) {
      const auto q = slide(p, p + length * direction);
      if (!q || !field_.motion_valid(p, *q, false)) continue;
      const double estimate = estimate_from(nearby, *q, radius);
      if (std::isinf(estimate) && !stuck_here) continue;
      const bool repeated = std::any_of(result.begin(), result.end(), [&](const Candidate& c) {
        return (c.position - *q).squaredNorm() < 1e-12;
      });
      if (!repeated) result.push_back({*q, estimate});
    }
  }
  std::stable_sort(result.begin(), result.end(), [](const Candidate& a, const Candidate& b) {
    return a.cost_to_go < b.cost_to_go;
  });
  return result;
}

}  // namespace lf::planner
