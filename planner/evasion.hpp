// A robot's reflex between replans: when a moving obstacle's latest motion reaches a robot on its
// dispatched path, a short straight dash clear of it, of the other robots' paths and of the
// static obstacles. Not in the LF paper; its loop reacts only at a replan's latency.
#pragma once

#include <string>
#include <vector>

#include "planner/instance.hpp"
#include "planner/obstacle_distance.hpp"

namespace lf::planner {

// A path in time, seconds from now: waypoint k is due at first_s + k * dt (first_s may be
// negative, a plan that began earlier); it stands at its first waypoint before and at its last
// after.
struct TimedPath {
  Path waypoints;
  double first_s = 0;
  double dt = 0.2;
  Vec3 at(double t) const;
};

struct EvasionSettings {
  // s ahead that a path is checked for setting off a dash: longer than a replan takes to react.
  double trigger_horizon_s = 1.2;
  // s ahead that a dash is checked, holding at its end: longer, so that running ahead of a person
  // along their way is not taken for getting out of it.
  double horizon_s = 2.0;
  double sample_s = 0.05;  // how finely
  // m of surface gap to a moving obstacle below which a robot's path sets off a dash. The plans
  // keep more (robot and moving margins); less means the obstacle did not move as predicted.
  double trigger_gap = 0.05;
  double clear_gap = 0.15;   // m a dash keeps from moving obstacles where it can
  double robot_gap = 0.05;   // m between robots' surfaces that a dash keeps
  double static_gap = 0.02;  // m from static obstacles and the workspace's sides
  double speed = 1.0;        // m/s of a dash
  // m/s^2 a robot is taken to change its velocity by when judging a path: a dash against its
  // momentum is slower to get it away than one along it.
  double acceleration = 3.0;
  std::vector<double> durations{0.4, 0.8};  // s a dash lasts before it holds
  int directions = 16;                      // in the horizontal plane (plus up and down in 3D)
  // Robots a dash may push out of its way when none keeps clear without: each gets a dash of its
  // own that keeps clear of it and keeps as much room from the moving obstacles. 0: none.
  int pushes = 2;
};

// One replan interval's situation: every robot's path and where it is, the moving obstacles as
// predicted from now (t = 0), and the static world of `environment` (workspace, agent_radius).
struct EvasionProblem {
  const Instance* environment = nullptr;
  std::vector<const ObstacleDistance*> static_distances;  // the static obstacles, any number
  std::vector<MovingObstacle> moving;                     // at constant velocity
  std::vector<TimedPath> paths;                           // by robot
  std::vector<Vec3> positions;                            // by robot: where each is now
  std::vector<Vec3> velocities;                           // by robot (none: at rest)
  // The grid a dash is laid on (the dispatched plan's): its current step is due at grid_first_s
  // (<= 0), steps dt apart.
  double grid_first_s = 0;
  double dt = 0.2;
};

struct Evasion {
  int robot = 0;
  std::string obstacle;      // the moving obstacle that set it off
  TimedPath path;            // on the grid, from its current step
  double gap_before = 0;     // m: the smallest surface gap to a moving obstacle on the old path
  double gap_after = 0;      // and on the dash
  int making_room_for = -1;  // the robot whose dash it clears the way for; -1: its own
};

// The smallest surface gap (negative: overlap) between a robot of `radius` on `path` and
// `moving` during [0, horizon_s], checked every sample_s; its radius grows as predicted.
double moving_gap(const TimedPath& path, double radius, const MovingObstacle& moving,
                  double horizon_s, double sample_s);

// Robots whose paths come closer than trigger_gap to a moving obstacle, most urgent first, each
// get the dash that keeps every gap best (the old path when none does better); later dashes are
// checked against earlier ones. Deterministic; touches nothing but its arguments.
std::vector<Evasion> plan_evasions(const EvasionProblem& problem,
                                   const EvasionSettings& settings = {});

}  // namespace lf::planner
