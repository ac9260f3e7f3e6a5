// A scripted pedestrian as a pedestrian file (pedestrian_file.hpp) or a generator describes it:
// its shape, its closed loop of waypoints and its walking speed. sim_fleet/scripted_obstacle.hpp
// walks it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lf::scenario {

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

}  // namespace lf::scenario
