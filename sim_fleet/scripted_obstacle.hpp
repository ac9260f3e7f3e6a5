// A scripted moving obstacle (a pedestrian): walks straight lines from waypoint to waypoint and
// from the last back to the first, forever, slowing for its turns; its centre is a function of
// time.
#pragma once

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "planner/instance.hpp"
#include "sim_fleet/walking_profile.hpp"

namespace lf::sim {

// Where a moving obstacle is at one instant.
using MovingShape = std::variant<planner::SphereObstacle, planner::CylinderObstacle>;

enum class MovingShapeKind { sphere, cylinder };

struct ScriptedObstacleSpec {
  std::string id;
  MovingShapeKind kind = MovingShapeKind::cylinder;
  double radius = 0.25;  // m
  double z_min = 0.0;    // m, cylinders only
  double z_max = 1.8;    // m, cylinders only
  // The centre's closed loop. z is a sphere's centre height and is ignored for cylinders.
  std::vector<Eigen::Vector3d> waypoints;
  double speed = 1.0;  // m/s
  // m/s^2 that the speed changes at, at most: a walker slows for a turn (to speed cos(turn), to a
  // stop from a right angle on) and speeds up after it, as people do. 0: at once, so a walker
  // turns back at full speed, which no person can.
  double max_acceleration = 0.0;
};

class ScriptedObstacle {
 public:
  // Throws std::invalid_argument for an empty id, no waypoints, a non-positive radius or a
  // negative speed or max_acceleration.
  explicit ScriptedObstacle(ScriptedObstacleSpec spec);

  // `elapsed` is the time since the script started (seconds).
  Eigen::Vector3d centre_at(double elapsed) const;
  Eigen::Vector3d velocity_at(double elapsed) const;
  MovingShape shape_at(double elapsed) const;
  // The planner's constant-velocity view of it, for publishing to the server.
  planner::MovingObstacle as_planner_obstacle(double elapsed) const;

  const ScriptedObstacleSpec& spec() const { return spec_; }

 private:
  struct Place {
    std::size_t leg = 0;  // from waypoint leg to the next one (cyclically)
    double along = 0;     // metres from the leg's start
    double speed = 0;     // m/s
  };
  Place place_at(double elapsed) const;
  const Eigen::Vector3d& waypoint(std::size_t i) const;

  ScriptedObstacleSpec spec_;
  std::vector<WalkingLeg> legs_;
  double loop_duration_ = 0;  // s
};

}  // namespace lf::sim
