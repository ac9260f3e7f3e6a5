// A scripted moving obstacle (a pedestrian): walks straight lines from waypoint to waypoint and
// from the last back to the first, forever, slowing for its turns; its centre is a function of
// time.
#pragma once

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "scenario/pedestrian_spec.hpp"
#include "sim_fleet/walking_profile.hpp"
#include "world/shapes.hpp"

namespace lf::sim {

// Where a moving obstacle is at one instant.
using MovingShape = std::variant<world::SphereObstacle, world::CylinderObstacle>;

using scenario::MovingShapeKind;
using scenario::ScriptedObstacleSpec;

// A scripted obstacle at one instant as a perception system sees it: its shape now and its
// velocity, for reporting to lf-server (obstacle_perception.hpp).
struct MovingObstacleSighting {
  std::string id;
  MovingShape shape;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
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
  // What a perception system sees of it at `elapsed`, for publishing to the server.
  MovingObstacleSighting sighting_at(double elapsed) const;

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
