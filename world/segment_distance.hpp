// Exact distances from points and straight segments to the analytic obstacle primitives
// (sphere, vertical cylinder, box): the validator's own geometry, independent of the planner's
// (ObstacleDistance, world/obstacle_distance.hpp), and the simulator's ground truth for a robot
// moving in a jump (sim_fleet/collision_monitor.hpp, observe_moves).
#pragma once

#include <string>

#include "world/shapes.hpp"

namespace lf::world::validation {

// Euclidean distance from p to the solid obstacle; 0 inside it.
double point_distance(const Obstacle& obstacle, const Vec3& p);

// Minimum over t in [0, 1] of point_distance((1 - t) a + t b); a == b gives the point distance.
double segment_distance(const Obstacle& obstacle, const Vec3& a, const Vec3& b);

// True when the bounding box of segment a-b grown by margin misses the obstacle's bounding box,
// which proves segment_distance > margin without computing it.
bool bounds_separated(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double margin);

// "sphere", "cylinder" or "box", for messages.
std::string kind_name(const Obstacle& obstacle);

}  // namespace lf::world::validation
