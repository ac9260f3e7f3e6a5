#include "sim_fleet/collision_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <variant>

#include "sim_fleet/primitive_distance.hpp"
#include "world/robot_body.hpp"
#include "world/segment_distance.hpp"
#include "world/swept_distance.hpp"

namespace lf::sim {
namespace {

constexpr int kNoEvent = -1;

const char* type_name(const world::Obstacle& obstacle) {
  if (std::holds_alternative<world::SphereObstacle>(obstacle)) return "sphere";
  if (std::holds_alternative<world::CylinderObstacle>(obstacle)) return "cylinder";
  return "box";
}

std::string obstacle_name(std::size_t index, const world::Obstacle& obstacle) {
  return std::string("obstacles[")
      .append(std::to_string(index))
      .append("] (")
      .append(type_name(obstacle))
      .append(")");
}

double signed_distance_to(const Eigen::Vector3d& point, const MovingShape& shape) {
  return std::visit([&](const auto& primitive) { return signed_distance(point, primitive); },
                    shape);
}

// Half the step of the central difference below, m: far below any shape's size, far above the
// rounding of distances of a few metres.
constexpr double kDifferenceStep = 1e-6;

// The robot's speed towards the person: v . n, n = -grad d at the centre (d the signed distance
// to the surface), i.e. the unit vector to the nearest surface point (horizontally to the axis
// beside a cylinder, to the centre of a sphere; deeper in from inside), as a central difference
// of d along v so that it is the very distance the monitor judges the contact by. A robot at
// rest, or whose velocity is not finite, is not approaching.
double approach_speed(const Eigen::Vector3d& centre, const Eigen::Vector3d& velocity,
                      const MovingShape& person) {
  const double speed = velocity.norm();
  if (speed == 0 || !std::isfinite(speed)) return 0;
  const Eigen::Vector3d step = velocity * (kDifferenceStep / speed);
  const double ahead = signed_distance_to(centre + step, person);
  const double behind = signed_distance_to(centre - step, person);
  return speed * (behind - ahead) / (2 * kDifferenceStep);
}

world::RobotBody body_of(const MonitoredRobot& robot) {
  return {robot.kind, robot.radius, robot.height};
}

// Robots a and b: the distance between their bodies that compares against r_a + r_b
// (world/robot_body.hpp) at the instant, or its least over synchronous straight moves from `from`
// to `to`.
double pair_distance(std::span<const MonitoredRobot> robots, std::span<const Eigen::Vector3d> from,
                     std::span<const Eigen::Vector3d> to, std::size_t a, std::size_t b) {
  const world::RobotBody body_a = body_of(robots[a]), body_b = body_of(robots[b]);
  const double radii = body_a.radius + body_b.radius;
  if (from.empty()) return radii + world::body_gap(body_a, to[a], body_b, to[b]);
  return radii + world::swept_body_gap(body_a, from[a], to[a], body_b, from[b], to[b]);
}

// Centre to a static obstacle's surface: signed at an instant, the closest over a move (0 inside).
double distance_to_obstacle(std::span<const Eigen::Vector3d> from,
                            std::span<const Eigen::Vector3d> to, std::size_t robot,
                            const world::Obstacle& obstacle) {
  if (from.empty()) return signed_distance(to[robot], obstacle);
  return world::validation::segment_distance(obstacle, from[robot], to[robot]);
}

// `from` and `commanded` are given (or not) together with moves.
void check_counts(const RobotMoves& moves, bool with_moves, std::size_t robots, std::size_t moving,
                  std::size_t moving_observed) {
  const std::size_t from = with_moves ? robots : 0;
  const bool commanded_ok =
      moves.commanded.empty() || (with_moves && moves.commanded.size() == robots);
  if (moves.to.size() != robots || moves.velocities.size() != robots || moves.from.size() != from ||
      !commanded_ok || moving_observed != moving) {
    throw std::invalid_argument("collision monitor: observed counts differ from the configured");
  }
}

}  // namespace

const char* to_string(CollisionKind kind) {
  switch (kind) {
    case CollisionKind::robot_robot:
      return "robot-robot";
    case CollisionKind::robot_obstacle:
      return "robot-obstacle";
    case CollisionKind::robot_moving_obstacle:
      return "robot-moving-obstacle";
  }
  return "unknown";
}

CollisionMonitor::CollisionMonitor(std::vector<MonitoredRobot> robots,
                                   std::vector<world::Obstacle> obstacles,
                                   std::vector<std::string> moving_obstacle_ids,
                                   const CollisionThresholds& thresholds)
    : robots_(std::move(robots)),
      obstacles_(std::move(obstacles)),
      moving_ids_(std::move(moving_obstacle_ids)),
      thresholds_(thresholds) {
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    obstacle_names_.push_back(obstacle_name(i, obstacles_[i]));
  }
  const std::size_t n = robots_.size();
  open_pairs_.assign(n * n, kNoEvent);
  open_obstacles_.assign(n * obstacles_.size(), kNoEvent);
  open_moving_.assign(n * moving_ids_.size(), kNoEvent);
  breached_pairs_.assign(open_pairs_.size(), 0);
  breached_obstacles_.assign(open_obstacles_.size(), 0);
  open_contacts_.assign(open_moving_.size(), kNoEvent);
  moving_approaches_.resize(moving_ids_.size());
}

void CollisionMonitor::observe(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
                               std::span<const Eigen::Vector3d> robot_velocities,
                               std::span<const MovingShape> moving_obstacles) {
  const RobotMoves at_instant{{}, robot_positions, robot_velocities, {}};
  check_counts(at_instant, false, robots_.size(), moving_ids_.size(), moving_obstacles.size());
  observe_all(now, at_instant, moving_obstacles);
}

void CollisionMonitor::observe_moves(fleet::TimeNs now, const RobotMoves& moves,
                                     std::span<const MovingShape> moving_obstacles) {
  check_counts(moves, true, robots_.size(), moving_ids_.size(), moving_obstacles.size());
  observe_all(now, moves, moving_obstacles);
}

void CollisionMonitor::observe_all(fleet::TimeNs now, const RobotMoves& moves,
                                   std::span<const MovingShape> moving) {
  observe_robot_pairs(now, moves);
  observe_obstacles(now, moves);
  observe_moving(now, moves, moving);
  previous_positions_.assign(moves.to.begin(), moves.to.end());
  previous_time_ = now;
}

void CollisionMonitor::observe(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
                               std::span<const MovingShape> moving_obstacles) {
  differenced_velocities_.assign(robot_positions.size(), Eigen::Vector3d::Zero());
  if (previous_time_ && now > *previous_time_ &&
      previous_positions_.size() == robot_positions.size()) {
    const double dt = fleet::seconds(now - *previous_time_);
    for (std::size_t i = 0; i < robot_positions.size(); ++i) {
      differenced_velocities_[i] = (robot_positions[i] - previous_positions_[i]) / dt;
    }
  }
  observe(now, robot_positions, differenced_velocities_, moving_obstacles);
}

void CollisionMonitor::observe_robot_pairs(fleet::TimeNs now, const RobotMoves& moves) {
  const std::size_t n = robots_.size();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const double distance = pair_distance(robots_, moves.from, moves.to, a, b);
      const double radii = robots_[a].radius + robots_[b].radius;
      summary_.min_robot_distance = std::min(summary_.min_robot_distance, distance);
      summary_.min_robot_gap = std::min(summary_.min_robot_gap, distance - radii);
      track_breach(breached_pairs_, a * n + b, distance - radii, summary_.robot_robot_breaches);
      const bool began = track(open_pairs_, a * n + b, now,
                               {CollisionKind::robot_robot, a, &robots_[b].id, distance,
                                radii - thresholds_.robot_robot_slack});
      if (began && !moves.commanded.empty())
        events_.back().commanded_distance =
            pair_distance(robots_, moves.from, moves.commanded, a, b);
    }
  }
}

void CollisionMonitor::observe_obstacles(fleet::TimeNs now, const RobotMoves& moves) {
  const std::size_t m = obstacles_.size();
  for (std::size_t robot = 0; robot < robots_.size(); ++robot) {
    const double radius = robots_[robot].radius;
    for (std::size_t k = 0; k < m; ++k) {
      const double distance = distance_to_obstacle(moves.from, moves.to, robot, obstacles_[k]);
      summary_.min_obstacle_distance = std::min(summary_.min_obstacle_distance, distance);
      summary_.min_obstacle_gap = std::min(summary_.min_obstacle_gap, distance - radius);
      track_breach(breached_obstacles_, robot * m + k, distance - radius,
                   summary_.robot_obstacle_breaches);
      const bool began = track(open_obstacles_, robot * m + k, now,
                               {CollisionKind::robot_obstacle, robot, &obstacle_names_[k], distance,
                                radius - thresholds_.obstacle_slack});
      if (began && !moves.commanded.empty()) {
        events_.back().commanded_distance =
            distance_to_obstacle(moves.from, moves.commanded, robot, obstacles_[k]);
      }
    }
  }
}

void CollisionMonitor::observe_moving(fleet::TimeNs now, const RobotMoves& moves,
                                      std::span<const MovingShape> moving) {
  const std::span<const Eigen::Vector3d> positions = moves.to;
  const std::size_t m = moving.size();
  for (std::size_t robot = 0; robot < robots_.size(); ++robot) {
    const double radius = robots_[robot].radius;
    for (std::size_t k = 0; k < m; ++k) {
      const double distance = signed_distance_to(positions[robot], moving[k]);
      summary_.min_moving_distance = std::min(summary_.min_moving_distance, distance);
      summary_.min_moving_gap = std::min(summary_.min_moving_gap, distance - radius);
      // The envelope breach is the contact: begun below a gap of 0, ended above release_margin.
      int& contact = open_contacts_[robot * m + k];
      if (contact == kNoEvent && distance - radius < 0) {
        contact = begin_contact(
            now, robot, k, approach_speed(positions[robot], moves.velocities[robot], moving[k]));
      } else if (contact != kNoEvent && distance - radius > thresholds_.release_margin) {
        contacts_[static_cast<std::size_t>(contact)].end = now;
        contact = kNoEvent;
      }
      MovingApproach& approach = moving_approaches_[k];
      if (distance - radius < approach.min_gap) {
        approach = {distance - radius, robots_[robot].id, now};
      }
      const bool began = track(open_moving_, robot * m + k, now,
                               {CollisionKind::robot_moving_obstacle, robot, &moving_ids_[k],
                                distance, radius - thresholds_.moving_obstacle_slack});
      if (began && !moves.commanded.empty())
        events_.back().commanded_distance = signed_distance_to(moves.commanded[robot], moving[k]);
    }
  }
}

bool CollisionMonitor::track(std::vector<int>& open_events, std::size_t key, fleet::TimeNs now,
                             const Proximity& proximity) {
  int& open = open_events[key];
  if (open == kNoEvent) {
    if (proximity.distance >= proximity.threshold) return false;
    open = static_cast<int>(events_.size());
    events_.push_back({proximity.kind, robots_[proximity.robot].id, *proximity.other, now,
                       std::nullopt, proximity.distance, proximity.distance, proximity.threshold,
                       std::nullopt});
    ++count_of(proximity.kind);
    return true;
  }
  CollisionEvent& event = events_[static_cast<std::size_t>(open)];
  event.min_distance = std::min(event.min_distance, proximity.distance);
  if (proximity.distance > proximity.threshold + thresholds_.release_margin) {
    event.end = now;
    open = kNoEvent;
  }
  return false;
}

// A breach is counted when the gap goes below 0 and ends above release_margin, like a collision.
void CollisionMonitor::track_breach(std::vector<char>& inside, std::size_t key, double gap,
                                    int& count) const {
  char& in = inside[key];
  if (!in && gap < 0) {
    in = 1;
    ++count;
  } else if (in && gap > thresholds_.release_margin) {
    in = 0;
  }
}

// A contact is a robot-moving breach too; the fault is decided once, at the onset, since what
// matters is whether the robot was still moving into the person when they touched. Returns the
// new contact's index.
int CollisionMonitor::begin_contact(fleet::TimeNs now, std::size_t robot, std::size_t person,
                                    double approach) {
  const bool at_fault = approach > thresholds_.at_fault_approach_speed;
  contacts_.push_back(
      {robots_[robot].id, moving_ids_[person], now, std::nullopt, approach, at_fault});
  ++summary_.robot_moving_breaches;
  ++summary_.robot_moving_contacts;
  if (at_fault) ++summary_.robot_moving_at_fault_contacts;
  return static_cast<int>(contacts_.size() - 1);
}

int& CollisionMonitor::count_of(CollisionKind kind) {
  switch (kind) {
    case CollisionKind::robot_robot:
      return summary_.robot_robot_collisions;
    case CollisionKind::robot_obstacle:
      return summary_.robot_obstacle_collisions;
    case CollisionKind::robot_moving_obstacle:
      break;
  }
  return summary_.robot_moving_collisions;
}

}  // namespace lf::sim
