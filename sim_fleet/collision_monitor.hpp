// Ground truth of a run: the closest approaches between robots (centres and surfaces) and from
// robots to static and moving obstacles, one collision event per contact onset, and the envelope
// breaches beside them (robots' spheres touching each other or an obstacle, collision or not).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "planner/instance.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

namespace lf::sim {

// A contact closer than these is a collision. The slack below the plan's own clearances (r_a + r_b
// between robots, r to obstacles) absorbs tracking error that no plan can know about.
struct CollisionThresholds {
  double robot_robot_slack = 0.1;       // centres closer than r_a + r_b - this
  double obstacle_slack = 0.05;         // centre closer than r - this to a static surface
  double moving_obstacle_slack = 0.05;  // centre closer than r - this to a moving surface
  // A contact (or breach) ends only this far above its threshold, so a robot grazing it is one
  // event.
  double release_margin = 0.01;
};

enum class CollisionKind { robot_robot, robot_obstacle, robot_moving_obstacle };

const char* to_string(CollisionKind kind);

struct CollisionEvent {
  CollisionKind kind = CollisionKind::robot_robot;
  std::string robot;
  std::string other;  // the other robot, "obstacles[i] (type)" or the moving obstacle's id
  fleet::TimeNs onset = 0;
  std::optional<fleet::TimeNs> end;  // empty while the contact lasts
  // Centre distance for robot pairs, centre-to-surface distance for obstacles (negative inside).
  double distance_at_onset = 0;
  double min_distance = 0;  // the smallest over the contact
  double threshold = 0;     // the distance below which it counts
};

struct MonitorSummary {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  double min_robot_distance = kNone;     // between centres
  double min_robot_gap = kNone;          // between surfaces: centre distance - r_a - r_b
  double min_obstacle_distance = kNone;  // centre to a static obstacle's surface
  double min_obstacle_gap = kNone;       // the same minus the robot's radius
  double min_moving_distance = kNone;    // centre to a moving obstacle's surface
  double min_moving_gap = kNone;
  int robot_robot_collisions = 0;
  int robot_obstacle_collisions = 0;
  int robot_moving_collisions = 0;
  // Envelope breaches, one per entry (as contacts are): surfaces closer than 0 (the gaps above),
  // i.e. centres closer than r_a + r_b, or a centre within r of an obstacle's surface. Every
  // collision is also a breach, not the other way round.
  int robot_robot_breaches = 0;
  int robot_obstacle_breaches = 0;
  int robot_moving_breaches = 0;
  int collisions() const {
    return robot_robot_collisions + robot_obstacle_collisions + robot_moving_collisions;
  }
  int breaches() const {
    return robot_robot_breaches + robot_obstacle_breaches + robot_moving_breaches;
  }
};

// One moving obstacle's closest approach to any robot over the run.
struct MovingApproach {
  double min_gap = MonitorSummary::kNone;  // obstacle surface to robot surface (negative: overlap)
  std::string robot;                       // the robot it came closest to; empty: no robot
  fleet::TimeNs at = 0;                    // when
};

struct MonitoredRobot {
  std::string id;
  double radius = 0;
};

class CollisionMonitor {
 public:
  CollisionMonitor(std::vector<MonitoredRobot> robots, std::vector<planner::Obstacle> obstacles,
                   std::vector<std::string> moving_obstacle_ids,
                   const CollisionThresholds& thresholds = {});

  // The robots' true centres (in the constructor's order) and the moving obstacles' shapes
  // (likewise) at `now`.
  void observe(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
               std::span<const MovingShape> moving_obstacles);

  const std::vector<CollisionEvent>& events() const { return events_; }
  const MonitorSummary& summary() const { return summary_; }
  // One per moving obstacle, in the constructor's order.
  const std::vector<MovingApproach>& moving_approaches() const { return moving_approaches_; }
  const CollisionThresholds& thresholds() const { return thresholds_; }

 private:
  // One (robot, other) distance seen now and the distance below which it is a collision.
  struct Contact {
    CollisionKind kind;
    std::size_t robot;
    const std::string* other;
    double distance;
    double threshold;
  };
  void track(std::vector<int>& open_events, std::size_t key, fleet::TimeNs now,
             const Contact& contact);
  void track_breach(std::vector<char>& inside, std::size_t key, double gap, int& count) const;
  void observe_robot_pairs(fleet::TimeNs now, std::span<const Eigen::Vector3d> positions);
  void observe_obstacles(fleet::TimeNs now, std::span<const Eigen::Vector3d> positions);
  void observe_moving(fleet::TimeNs now, std::span<const Eigen::Vector3d> positions,
                      std::span<const MovingShape> moving);
  int& count_of(CollisionKind kind);

  std::vector<MonitoredRobot> robots_;
  std::vector<planner::Obstacle> obstacles_;
  std::vector<std::string> obstacle_names_;
  std::vector<std::string> moving_ids_;
  CollisionThresholds thresholds_;
  // The open contact's event index per (robot, other) key, or -1 when not in contact.
  std::vector<int> open_pairs_;      // robot a * n + robot b (a < b)
  std::vector<int> open_obstacles_;  // robot * obstacles + obstacle
  std::vector<int> open_moving_;     // robot * moving obstacles + moving obstacle
  // Whether each (robot, other) under the same keys is inside the envelope now.
  std::vector<char> breached_pairs_, breached_obstacles_, breached_moving_;
  std::vector<CollisionEvent> events_;
  MonitorSummary summary_;
  std::vector<MovingApproach> moving_approaches_;
};

}  // namespace lf::sim
