#include "bench/collision_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/geometry.hpp"
#include "planner/validator/obstacle_distance.hpp"

namespace lf::bench {

using planner::Vec3;

namespace {
constexpr std::size_t kEventsKeptPerKind = 10;
// Rounding slack when asking whether a commanded move kept the plan's clearance.
constexpr double kPlanTolerance = 1e-6;

double checked_tick(double step_duration) {
  if (!(step_duration > 0) || !std::isfinite(step_duration))
    throw std::invalid_argument("collision monitor: the tick (step_duration) must be positive");
  return step_duration;
}

constexpr int kNoTick = std::numeric_limits<int>::min();

// Robot i's velocity: the executor's when it models one, else the plan's motion over the tick.
// Not the difference of the kinematic executor's positions: its tracking noise is drawn afresh
// each tick, so that difference moves a resting robot at sqrt(2) sigma per tick, far above any
// at-fault threshold.
Vec3 robot_velocity(const ExecutedStep& step, std::size_t i, double tick_seconds) {
  if (i < step.velocities.size()) return step.velocities[i];
  if (i >= step.commanded.size() || i >= step.departed.size()) return Vec3::Zero();
  return (step.commanded[i] - step.departed[i]) / tick_seconds;
}

// Closest approach of two robots moving synchronously and linearly from p0, q0 to p1, q1: the
// planner's own swept distance, so that the truth judges moves as the plans were made.
double synchronous_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  return std::sqrt(planner::swept_squared_distance(p0, p1, q0, q1));
}
}  // namespace

CollisionMonitor::CollisionMonitor(const planner::Instance& arena,
                                   std::vector<std::string> robot_ids,
                                   const CollisionCriterion& criterion)
    : agent_radius_(arena.agent_radius),
      tick_seconds_(checked_tick(arena.step_duration)),
      ids_(std::move(robot_ids)),
      criterion_(criterion),
      geometry_(arena),
      obstacles_(arena.obstacles),
      pairs_inside_(ids_.size() * ids_.size(), 0),
      static_inside_(ids_.size(), 0),
      pairs_collided_(ids_.size() * ids_.size(), kNoTick),
      static_collided_(ids_.size(), kNoTick) {}

void CollisionMonitor::check_move(int tick, const std::vector<Vec3>& before,
                                  const ExecutedStep& step, const PedestrianCrowd& crowd) {
  check_robot_pairs(tick, before, step);
  check_static(tick, before, step);
  check_static_envelope(before, step);
  check_pedestrians(tick, step, crowd);
}

// A breach is counted when the gap goes below 0 and ends above release_margin, so that a robot
// grazing the envelope is one breach. True when one begins.
bool CollisionMonitor::track_breach(char& inside, double gap, int& count) const {
  if (!inside && gap < 0) {
    inside = 1;
    ++count;
    return true;
  }
  if (inside && gap > criterion_.release_margin) inside = 0;
  return false;
}

// True the first time something collides in `tick`, so that sub-steps count once per tick.
bool CollisionMonitor::first_this_tick(int& last_tick, int tick) {
  if (last_tick == tick) return false;
  last_tick = tick;
  return true;
}

// A robot-pedestrian breach is a contact, judged once at its first tick: the robot is at fault
// when it was still moving into the person then (v . n above the threshold, n the unit vector
// from its centre to the person's nearest point).
void CollisionMonitor::count_contact(const Vec3& velocity, const Vec3& towards_person) {
  ++tally_.robot_pedestrian_contacts;
  if (velocity.dot(towards_person) > criterion_.at_fault_approach_speed)
    ++tally_.robot_pedestrian_at_fault_contacts;
}

// The nearest static surface to each robot's move; obstacles whose bounds are farther than both
// the smallest distance so far and the release distance can change neither, so are skipped.
void CollisionMonitor::check_static_envelope(const std::vector<Vec3>& before,
                                             const ExecutedStep& step) {
  const double release = agent_radius_ + criterion_.release_margin;
  for (std::size_t i = 0; i < step.executed.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const planner::Obstacle& obstacle : obstacles_) {
      const double margin = std::max(release, tally_.min_obstacle_clearance);
      if (planner::validation::bounds_separated(obstacle, before[i], step.executed[i], margin))
        continue;
      nearest = std::min(
          nearest, planner::validation::segment_distance(obstacle, before[i], step.executed[i]));
    }
    tally_.min_obstacle_clearance = std::min(tally_.min_obstacle_clearance, nearest);
    track_breach(static_inside_[i], nearest - agent_radius_, tally_.robot_obstacle_breaches);
  }
}

void CollisionMonitor::check_robot_pairs(int tick, const std::vector<Vec3>& before,
                                         const ExecutedStep& step) {
  const std::vector<Vec3>& after = step.executed;
  const double limit = 2 * agent_radius_ - criterion_.robot_robot_slack;
  for (std::size_t i = 0; i < after.size(); ++i) {
    for (std::size_t j = i + 1; j < after.size(); ++j) {
      const double distance = synchronous_distance(before[i], after[i], before[j], after[j]);
      tally_.min_robot_distance = std::min(tally_.min_robot_distance, distance);
      track_breach(pairs_inside_[i * after.size() + j], distance - 2 * agent_radius_,
                   tally_.robot_robot_breaches);
      if (distance >= limit || !first_this_tick(pairs_collided_[i * after.size() + j], tick))
        continue;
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
    if (geometry_.segment_clear(before[i], step.executed[i], radius) ||
        !first_this_tick(static_collided_[i], tick))
      continue;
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
  pedestrians_inside_.resize(step.executed.size() * pedestrians.size(), 0);
  pedestrians_collided_.resize(pedestrians_inside_.size(), kNoTick);
  for (std::size_t i = 0; i < step.executed.size(); ++i) {
    for (std::size_t p = 0; p < pedestrians.size(); ++p) {
      const double clearance = crowd.surface_distance(p, step.executed[i]);
      tally_.min_pedestrian_clearance = std::min(tally_.min_pedestrian_clearance, clearance);
      const std::size_t k = i * pedestrians.size() + p;
      if (track_breach(pedestrians_inside_[k], clearance - agent_radius_,
                       tally_.robot_pedestrian_breaches))
        count_contact(robot_velocity(step, i, tick_seconds_),
                      crowd.direction_to(p, step.executed[i]));
      if (clearance >= limit || !first_this_tick(pedestrians_collided_[k], tick)) continue;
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
