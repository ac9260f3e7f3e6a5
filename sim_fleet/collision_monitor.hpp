// Ground truth of a run: the closest approaches between robots (centres and surfaces) and from
// robots to static and moving obstacles, one collision event per onset, the envelope breaches
// beside them (robots' spheres touching each other or an obstacle, collision or not), and the
// robot-person contacts classified by fault (ISO 3691-4's passive safety: a robot touching a
// person must be stopped). lf-sim observes true states at instants; an executor that jumps its
// robots from position to position (the loop benchmark's) observes the straight moves between.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "sim_fleet/scripted_obstacle.hpp"
#include "world/shapes.hpp"

namespace lf::sim {

// An approach closer than these is a collision. The slack below the plan's own clearances (r_a +
// r_b between robots, r to obstacles) absorbs tracking error that no plan can know about. Between
// a multirotor and a ground robot, or two ground robots, "centres" are their bodies' distance
// (CollisionMonitor): horizontal, or apart when the multirotor is above the ground robot's top.
struct CollisionThresholds {
  double robot_robot_slack = 0.1;       // centres closer than r_a + r_b - this
  double obstacle_slack = 0.05;         // centre closer than r - this to a static surface
  double moving_obstacle_slack = 0.05;  // centre closer than r - this to a moving surface
  // A collision (or breach, or contact) ends only this far above its threshold, so a robot
  // grazing it is one event.
  double release_margin = 0.01;
  // A robot-person contact is the robot's fault when the robot's velocity towards the person at
  // its onset is above this (m/s): it was not stopped. Otherwise it is the person's.
  double at_fault_approach_speed = 0.1;
};

enum class CollisionKind { robot_robot, robot_obstacle, robot_moving_obstacle };

const char* to_string(CollisionKind kind);

struct CollisionEvent {
  CollisionKind kind = CollisionKind::robot_robot;
  std::string robot;
  std::string other;  // the other robot, "obstacles[i] (type)" or the moving obstacle's id
  fleet::TimeNs onset = 0;
  std::optional<fleet::TimeNs> end;  // empty while the collision lasts
  // Centre distance for robot pairs, centre-to-surface distance for obstacles (negative inside).
  double distance_at_onset = 0;
  double min_distance = 0;  // the smallest over the collision
  double threshold = 0;     // the distance below which it counts
  // The same distance at the onset for the move the robot was commanded (RobotMoves::commanded;
  // empty otherwise): at or above the plan's own clearance (threshold + the slack), the tracking
  // error alone made the collision; below it, the robot was sent there.
  std::optional<double> commanded_distance;
};

// A robot's centre within its radius of a moving obstacle's (a person's) surface: the same episode
// as a robot-moving envelope breach, judged at its onset by who was moving into whom.
struct ContactEvent {
  std::string robot;
  std::string other;  // the moving obstacle's id
  fleet::TimeNs onset = 0;
  std::optional<fleet::TimeNs> end;  // empty while the contact lasts
  // The robot's true velocity towards the person at the onset, m/s (negative: moving away).
  double approach_speed = 0;
  bool at_fault = false;  // approach_speed above CollisionThresholds::at_fault_approach_speed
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
  // Envelope breaches, one per entry (as collisions are): surfaces closer than 0 (the gaps above),
  // i.e. centres closer than r_a + r_b, or a centre within r of an obstacle's surface. Every
  // collision is also a breach, not the other way round.
  int robot_robot_breaches = 0;
  int robot_obstacle_breaches = 0;
  int robot_moving_breaches = 0;
  // Robot-person contacts: the robot_moving_breaches again (one per entry), and those of them the
  // robot is at fault for (moving towards the person faster than at_fault_approach_speed).
  int robot_moving_contacts = 0;
  int robot_moving_at_fault_contacts = 0;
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

// A robot's body (world/robot_body.hpp): a multirotor's sphere, or a ground robot's cylinder up
// to `height`, which a multirotor clears by flying its own radius above it.
struct MonitoredRobot {
  std::string id;
  double radius = 0;
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  double height = 0;  // m, the z of a ground robot's top
};

// The robots' straight, synchronous moves since the previous observation, for an executor whose
// robots jump between positions (each span in the monitor's robot order).
struct RobotMoves {
  std::span<const Eigen::Vector3d> from;
  std::span<const Eigen::Vector3d> to;
  std::span<const Eigen::Vector3d> velocities;  // at `to`, for the contacts' fault
  // Optional (empty: none): where the robots were told to go from `from`, without tracking error;
  // each new collision then records its distance on that move (CollisionEvent::commanded_distance).
  std::span<const Eigen::Vector3d> commanded;
};

class CollisionMonitor {
 public:
  CollisionMonitor(std::vector<MonitoredRobot> robots, std::vector<world::Obstacle> obstacles,
                   std::vector<std::string> moving_obstacle_ids,
                   const CollisionThresholds& thresholds = {});

  // The robots' true centres and velocities (in the constructor's order) and the moving obstacles'
  // shapes (likewise) at `now`. Throws std::invalid_argument for counts that differ from those.
  void observe(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
               std::span<const Eigen::Vector3d> robot_velocities,
               std::span<const MovingShape> moving_obstacles);
  // The same without velocities: each robot's is its displacement since the previous observation
  // over the time between (zero at the first), for callers that have positions only.
  void observe(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
               std::span<const MovingShape> moving_obstacles);
  // The option for executors that move robots in jumps (the loop benchmark's): robot pairs are
  // judged on their closest approach over the moves (the planner's swept distance, as the problem
  // definition judges plans), static obstacles on each move's segment (the validator's exact
  // distance, 0 inside), moving obstacles at `to` as observe() does. Throws
  // std::invalid_argument for counts that differ from the constructor's.
  void observe_moves(fleet::TimeNs now, const RobotMoves& moves,
                     std::span<const MovingShape> moving_obstacles);

  const std::vector<CollisionEvent>& events() const { return events_; }
  const std::vector<ContactEvent>& contacts() const { return contacts_; }
  const MonitorSummary& summary() const { return summary_; }
  // One per moving obstacle, in the constructor's order.
  const std::vector<MovingApproach>& moving_approaches() const { return moving_approaches_; }
  const CollisionThresholds& thresholds() const { return thresholds_; }

 private:
  // One (robot, other) distance seen now and the distance below which it is a collision.
  struct Proximity {
    CollisionKind kind;
    std::size_t robot;
    const std::string* other;
    double distance;
    double threshold;
  };
  // True when a collision begins with this observation.
  bool track(std::vector<int>& open_events, std::size_t key, fleet::TimeNs now,
             const Proximity& proximity);
  void track_breach(std::vector<char>& inside, std::size_t key, double gap, int& count) const;
  int begin_contact(fleet::TimeNs now, std::size_t robot, std::size_t person, double approach);
  // `moves.from` empty: the robots are observed at `moves.to` only.
  void observe_all(fleet::TimeNs now, const RobotMoves& moves, std::span<const MovingShape> moving);
  void observe_robot_pairs(fleet::TimeNs now, const RobotMoves& moves);
  void observe_obstacles(fleet::TimeNs now, const RobotMoves& moves);
  void observe_moving(fleet::TimeNs now, const RobotMoves& moves,
                      std::span<const MovingShape> moving);
  int& count_of(CollisionKind kind);

  std::vector<MonitoredRobot> robots_;
  std::vector<world::Obstacle> obstacles_;
  std::vector<std::string> obstacle_names_;
  std::vector<std::string> moving_ids_;
  CollisionThresholds thresholds_;
  // The open collision's event index per (robot, other) key, or -1 when not colliding.
  std::vector<int> open_pairs_;      // robot a * n + robot b (a < b)
  std::vector<int> open_obstacles_;  // robot * obstacles + obstacle
  std::vector<int> open_moving_;     // robot * moving obstacles + moving obstacle
  // Whether each robot pair and (robot, obstacle) under the same keys is inside the envelope now.
  std::vector<char> breached_pairs_, breached_obstacles_;
  // The open contact's index per (robot, moving obstacle) key, or -1: a moving obstacle inside a
  // robot's envelope is a contact.
  std::vector<int> open_contacts_;
  std::vector<CollisionEvent> events_;
  std::vector<ContactEvent> contacts_;
  MonitorSummary summary_;
  std::vector<MovingApproach> moving_approaches_;
  // The previous observation, for the velocities of the position-only observe().
  std::vector<Eigen::Vector3d> previous_positions_;
  std::optional<fleet::TimeNs> previous_time_;
  std::vector<Eigen::Vector3d> differenced_velocities_;
};

}  // namespace lf::sim
