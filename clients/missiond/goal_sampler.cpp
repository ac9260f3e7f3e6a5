#include "clients/missiond/goal_sampler.hpp"

#include <algorithm>
#include <utility>

namespace lf::missions {

namespace {

// The largest radius of the fleet file, for the obstacle distance's cap.
double largest_radius(const scenario::Scenario& fleet) {
  double largest = fleet.agent_radius;
  for (const scenario::Scenario::Agent& agent : fleet.agents)
    largest = std::max(largest, agent.radius.value_or(fleet.agent_radius));
  return largest;
}

}  // namespace

GoalSampler::GoalSampler(const scenario::Scenario& fleet, const Region& region, std::uint64_t seed,
                         SamplerOptions options)
    : fleet_(fleet),
      spacing_margin_(options.spacing_margin),
      clearance_margin_(options.clearance_margin),
      region_(region),
      // Only "at least the clearance?" is asked, so the distance may saturate just above it.
      obstacles_(fleet.workspace, fleet.obstacles, fleet.octomap.get(),
                 largest_radius(fleet) + options.clearance_margin + 0.1),
      spacing_(2 * fleet.agent_radius + options.spacing_margin),
      clearance_(fleet.agent_radius + options.clearance_margin),
      min_travel_(options.min_travel < 0 ? 2 * fleet.agent_radius : options.min_travel),
      attempts_(std::max(1, options.attempts)),
      random_(seed),
      reachable_(std::move(options.reachable)) {}

world::RobotBody GoalSampler::body_at(const std::string& robot, const Vec3& p) const {
  const auto kind =
      fleet_.workspace.planar() ? world::RobotKind::ground : world::RobotKind::multirotor;
  world::RobotBody body{kind, fleet_.agent_radius, p.z() + fleet_.agent_radius};
  for (const scenario::Scenario::Agent& agent : fleet_.agents) {
    if (agent.id != robot) continue;
    body.kind = agent.kind.value_or(kind);
    body.radius = agent.radius.value_or(fleet_.agent_radius);
    body.height = agent.height.value_or(agent.start.z() + body.radius);
  }
  return body;
}

std::optional<double> GoalSampler::plane_of(const std::string& robot) const {
  for (const scenario::Scenario::Agent& agent : fleet_.agents)
    if (agent.id == robot && body_at(robot, agent.start).kind == world::RobotKind::ground)
      return agent.start.z();
  return std::nullopt;
}

bool GoalSampler::goal_valid(const std::string& robot, const Vec3& p,
                             const std::vector<Occupant>& occupied) const {
  const world::RobotBody body = body_at(robot, p);
  const bool ground = body.kind == world::RobotKind::ground;
  if (const auto plane = plane_of(robot); plane && p.z() != *plane) return false;
  // A ground robot's z is its plane's, which the region's heights (for multirotors) need not hold.
  Vec3 in_region = p;
  if (ground) in_region.z() = std::clamp(p.z(), region_.min.z(), region_.max.z());
  if (!region_.contains(in_region)) return false;
  const world::Workspace& workspace = fleet_.workspace;
  for (int axis = 0; axis < (ground ? 2 : 3); ++axis) {
    if (workspace.min[axis] == workspace.max[axis]) continue;
    if (p[axis] < workspace.min[axis] + body.radius || p[axis] > workspace.max[axis] - body.radius)
      return false;
  }
  for (const Occupant& other : occupied)
    if (!world::bodies_apart(body, p, body_at(other.robot, other.position), other.position,
                             spacing_margin_))
      return false;
  const double clearance = body.radius + clearance_margin_;
  return obstacles_(p, clearance) >= clearance;
}

std::optional<Vec3> GoalSampler::sample(const std::string& robot, const std::optional<Vec3>& from,
                                        const std::vector<Occupant>& occupied) {
  const double min_travel = min_travel_;
  const std::optional<double> plane = plane_of(robot);
  for (int attempt = 0; attempt < attempts_; ++attempt) {
    Vec3 p = draw();
    if (plane) p.z() = *plane;
    const bool too_near = from && attempt < attempts_ / 2 && (p - *from).norm() < min_travel;
    if (!too_near && goal_valid(robot, p, occupied) && reachable(p)) return p;
  }
  return std::nullopt;
}

bool GoalSampler::goal_valid(const Vec3& p, const std::vector<Vec3>& occupied) const {
  if (!region_.contains(p)) return false;
  if (std::any_of(occupied.begin(), occupied.end(),
                  [&](const Vec3& q) { return (p - q).norm() < spacing_; }))
    return false;
  return obstacles_(p, clearance_) >= clearance_;
}

std::optional<Vec3> GoalSampler::sample(const std::optional<Vec3>& from,
                                        const std::vector<Vec3>& occupied) {
  for (int attempt = 0; attempt < attempts_; ++attempt) {
    const Vec3 p = draw();
    const bool too_near = from && attempt < attempts_ / 2 && (p - *from).norm() < min_travel_;
    if (!too_near && goal_valid(p, occupied) && reachable(p)) return p;
  }
  return std::nullopt;
}

bool GoalSampler::reachable(const Vec3& p) {
  if (!reachable_ || reachable_(p)) return true;
  ++unreachable_candidates_;
  return false;
}

double GoalSampler::uniform(double low, double high) {
  if (!(high > low)) return low;
  const double unit = static_cast<double>(random_() >> 11) * 0x1.0p-53;  // [0, 1)
  return low + (high - low) * unit;
}

Vec3 GoalSampler::draw() {
  // Evaluated in x, y, z order on purpose: the sequence must not depend on argument order.
  const double x = uniform(region_.min.x(), region_.max.x());
  const double y = uniform(region_.min.y(), region_.max.y());
  const double z = uniform(region_.min.z(), region_.max.z());
  return {x, y, z};
}

}  // namespace lf::missions
