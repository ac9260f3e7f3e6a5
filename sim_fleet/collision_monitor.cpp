#include "sim_fleet/collision_monitor.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <variant>

#include "sim_fleet/primitive_distance.hpp"

namespace lf::sim {
namespace {

constexpr int kNoEvent = -1;

const char* type_name(const planner::Obstacle& obstacle) {
  if (std::holds_alternative<planner::SphereObstacle>(obstacle)) return "sphere";
  if (std::holds_alternative<planner::CylinderObstacle>(obstacle)) return "cylinder";
  return "box";
}

std::string obstacle_name(std::size_t index, const planner::Obstacle& obstacle) {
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
                                   std::vector<planner::Obstacle> obstacles,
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
  breached_moving_.assign(open_moving_.size(), 0);
  moving_approaches_.resize(moving_ids_.size());
}

void CollisionMonitor::observe(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
                               std::span<const MovingShape> moving_obstacles) {
  if (robot_positions.size() != robots_.size() || moving_obstacles.size() != moving_ids_.size()) {
    throw std::invalid_argument("collision monitor: observed counts differ from the configured");
  }
  observe_robot_pairs(now, robot_positions);
  observe_obstacles(now, robot_positions);
  observe_moving(now, robot_positions, moving_obstacles);
}

void CollisionMonitor::observe_robot_pairs(fleet::TimeNs now,
                                           std::span<const Eigen::Vector3d> positions) {
  const std::size_t n = robots_.size();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const double distance = (positions[a] - positions[b]).norm();
      const double radii = robots_[a].radius + robots_[b].radius;
      summary_.min_robot_distance = std::min(summary_.min_robot_distance, distance);
      summary_.min_robot_gap = std::min(summary_.min_robot_gap, distance - radii);
      track_breach(breached_pairs_, a * n + b, distance - radii, summary_.robot_robot_breaches);
      track(open_pairs_, a * n + b, now,
            {CollisionKind::robot_robot, a, &robots_[b].id, distance,
             radii - thresholds_.robot_robot_slack});
    }
  }
}

void CollisionMonitor::observe_obstacles(fleet::TimeNs now,
                                         std::span<const Eigen::Vector3d> positions) {
  const std::size_t m = obstacles_.size();
  for (std::size_t robot = 0; robot < robots_.size(); ++robot) {
    const double radius = robots_[robot].radius;
    for (std::size_t k = 0; k < m; ++k) {
      const double distance = signed_distance(positions[robot], obstacles_[k]);
      summary_.min_obstacle_distance = std::min(summary_.min_obstacle_distance, distance);
      summary_.min_obstacle_gap = std::min(summary_.min_obstacle_gap, distance - radius);
      track_breach(breached_obstacles_, robot * m + k, distance - radius,
                   summary_.robot_obstacle_breaches);
      track(open_obstacles_, robot * m + k, now,
            {CollisionKind::robot_obstacle, robot, &obstacle_names_[k], distance,
             radius - thresholds_.obstacle_slack});
    }
  }
}

void CollisionMonitor::observe_moving(fleet::TimeNs now, std::span<const Eigen::Vector3d> positions,
                                      std::span<const MovingShape> moving) {
  const std::size_t m = moving.size();
  for (std::size_t robot = 0; robot < robots_.size(); ++robot) {
    const double radius = robots_[robot].radius;
    for (std::size_t k = 0; k < m; ++k) {
      const double distance = signed_distance_to(positions[robot], moving[k]);
      summary_.min_moving_distance = std::min(summary_.min_moving_distance, distance);
      summary_.min_moving_gap = std::min(summary_.min_moving_gap, distance - radius);
      track_breach(breached_moving_, robot * m + k, distance - radius,
                   summary_.robot_moving_breaches);
      MovingApproach& approach = moving_approaches_[k];
      if (distance - radius < approach.min_gap) {
        approach = {distance - radius, robots_[robot].id, now};
      }
      track(open_moving_, robot * m + k, now,
            {CollisionKind::robot_moving_obstacle, robot, &moving_ids_[k], distance,
             radius - thresholds_.moving_obstacle_slack});
    }
  }
}

void CollisionMonitor::track(std::vector<int>& open_events, std::size_t key, fleet::TimeNs now,
                             const Contact& contact) {
  int& open = open_events[key];
  if (open == kNoEvent) {
    if (contact.distance >= contact.threshold) return;
    open = static_cast<int>(events_.size());
    events_.push_back({contact.kind, robots_[contact.robot].id, *contact.other, now, std::nullopt,
                       contact.distance, contact.distance, contact.threshold});
    ++count_of(contact.kind);
    return;
  }
  CollisionEvent& event = events_[static_cast<std::size_t>(open)];
  event.min_distance = std::min(event.min_distance, contact.distance);
  if (contact.distance > contact.threshold + thresholds_.release_margin) {
    event.end = now;
    open = kNoEvent;
  }
}

// A breach is counted when the gap goes below 0 and ends above release_margin, like a contact.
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
