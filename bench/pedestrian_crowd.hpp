// Pedestrians for the closed-loop benchmark: vertical cylinders that walk straight across the
// arena at constant speed, ignore the robots, and re-enter from a random side once they leave.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "planner/instance.hpp"

namespace lf::bench {

struct PedestrianSpec {
  double radius = 0.25;
  double z_min = 0;
  double z_max = 2;
  double min_speed = 0.5;  // m/s, uniform in [min, max] per crossing
  double max_speed = 1.0;
  // What the planner is told about the prediction's uncertainty (MovingObstacle::radius_growth).
  double radius_growth = 0.05;
  // A pedestrian enters with its edge this far outside the workspace boundary: never on top of a
  // robot, and in sight of the planner for 0.3-0.6 s before it steps in.
  double spawn_gap = 0.3;
  // A spawn point closer than this to a robot's surface is drawn again (a safeguard: the gap
  // already keeps spawns off the robots).
  double spawn_clearance = 0.1;
};

struct Pedestrian {
  std::string id;
  planner::Vec2 position;
  planner::Vec2 velocity;  // m/s
  double remaining = 0;    // metres left until it has crossed and left the workspace
  int entered_tick = 0;    // the tick of its latest (re-)entry
};

class PedestrianCrowd {
 public:
  // Everyone enters at tick 0, clear of the robots at `robots`.
  PedestrianCrowd(const planner::Workspace& workspace, const PedestrianSpec& spec, int count,
                  std::uint64_t seed, const std::vector<planner::Vec3>& robots,
                  double robot_radius);

  // Walks everyone for dt seconds; whoever has left re-enters at `tick`, clear of the robots.
  void advance(double dt, int tick, const std::vector<planner::Vec3>& robots);

  const std::vector<Pedestrian>& pedestrians() const { return pedestrians_; }
  const PedestrianSpec& spec() const { return spec_; }
  // Where they are now, with their true velocities, for the planner.
  std::vector<planner::MovingObstacle> moving_obstacles() const;
  // Distance from p to the surface of pedestrian i's cylinder (0 inside it).
  double surface_distance(std::size_t i, const planner::Vec3& p) const;
  // The unit vector from p to the nearest point of pedestrian i's cylinder (horizontally to its
  // axis beside it, vertically above or below it); from inside, horizontally to the axis; zero on
  // the axis inside.
  planner::Vec3 direction_to(std::size_t i, const planner::Vec3& p) const;

 private:
  void enter(Pedestrian& pedestrian, int tick, const std::vector<planner::Vec3>& robots);
  bool clear_of_robots(const planner::Vec2& spawn, const std::vector<planner::Vec3>& robots) const;

  planner::Workspace workspace_;
  PedestrianSpec spec_;
  double robot_radius_;
  std::mt19937_64 rng_;
  std::vector<Pedestrian> pedestrians_;
};

}  // namespace lf::bench
