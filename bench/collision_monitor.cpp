#include "bench/collision_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace lf::bench {

using planner::Vec3;

namespace {
constexpr std::size_t kEventsKeptPerKind = 10;
// Rounding slack when asking whether a commanded move kept the plan's clearance.
constexpr double kPlanTolerance = 1e-6;
}  // namespace

double synchronous_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  // The offset is linear in the shared parameter, so its squared length is a quadratic.
  const Vec3 offset = p0 - q0;
  const Vec3 drift = (p1 - q1) - offset;
  const double drift_squared = drift.squaredNorm();
  const double t =
      drift_squared > 0 ? std::clamp(-offset.dot(drift) / drift_squared, 0.0, 1.0) : 0.0;
  return (offset + t * drift).norm();
}

CollisionMonitor::CollisionMonitor(const planner::Instance& arena,
                                   std::vector<std::string> robot_ids,
                                   const CollisionCriterion& criterion)
    : agent_radius_(arena.agent_radius),
      ids_(std::move(robot_ids)),
      criterion_(criterion),
      geometry_(arena) {}

void CollisionMonitor::check_move(int tick, const std::vector<Vec3>& before,
                                  const ExecutedStep& step, const PedestrianCrowd& crowd) {
  check_robot_pairs(tick, before, step);
  check_static(tick, before, step);
  check_pedestrians(tick, step, crowd);
}

void CollisionMonitor::check_robot_pairs(int tick, const std::vector<Vec3>& before,
                                         const ExecutedStep& step) {
  const std::vector<Vec3>& after = step.executed;
  const double limit = 2 * agent_radius_ - criterion_.robot_robot_slack;
  for (std::size_t i = 0; i < after.size(); ++i) {
    for (std::size_t j = i + 1; j < after.size(); ++j) {
      const double distance = synchronous_distance(before[i], after[i], before[j], after[j]);
      tally_.min_robot_distance = std::min(tally_.min_robot_distance, distance);
      if (distance >= limit) continue;
      ++tally_.robot_robot;
      const double commanded =
          synchronous_distance(before[i], step.commanded[i], before[j], step.commanded[j]);
      report({tick, "robot-robot", ids_[i], ids_[j], distance, commanded,
              commanded >= 2 * agent_radius_ - kPlanTolerance});
    }
  }
}

// The swept sphere covers the tick positions and everything between them.
void CollisionMonitor::check_static(int tick, const std::vector<Vec3>& before,
                                    const ExecutedStep& step) {
  const double radius = agent_radius_ - criterion_.obstacle_slack;
  for (std::size_t i = 0; i < step.executed.size(); ++i) {
    if (geometry_.segment_clear(before[i], step.executed[i], radius)) continue;
    ++tally_.robot_obstacle;
    const bool commanded_clear =
        geometry_.segment_clear(before[i], step.commanded[i], agent_radius_ - kPlanTolerance);
    report({tick, "robot-obstacle", ids_[i], "", 0, std::nan(""), commanded_clear});
  }
}

void CollisionMonitor::check_pedestrians(int tick, const ExecutedStep& step,
                                         const PedestrianCrowd& crowd) {
  const double limit = agent_radius_ - criterion_.pedestrian_slack;
  const auto& pedestrians = crowd.pedestrians();
  for (std::size_t i = 0; i < step.executed.size(); ++i) {
    for (std::size_t p = 0; p < pedestrians.size(); ++p) {
      const double clearance = crowd.surface_distance(p, step.executed[i]);
      tally_.min_pedestrian_clearance = std::min(tally_.min_pedestrian_clearance, clearance);
      if (clearance >= limit) continue;
      ++tally_.robot_pedestrian;
      const double commanded = crowd.surface_distance(p, step.commanded[i]);
      report({tick, "robot-pedestrian", ids_[i], pedestrians[p].id, clearance, commanded,
              commanded >= agent_radius_ - kPlanTolerance});
    }
  }
}

void CollisionMonitor::report(CollisionEvent event) {
  const auto same_kind =
      std::count_if(tally_.first_events.begin(), tally_.first_events.end(),
                    [&](const CollisionEvent& e) { return e.kind == event.kind; });
  if (static_cast<std::size_t>(same_kind) < kEventsKeptPerKind)
    tally_.first_events.push_back(std::move(event));
}

}  // namespace lf::bench
