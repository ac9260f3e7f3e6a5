// Braking-distance control barrier functions for a double-integrator robot, each written as one
// linear constraint (a half-space) on the robot's acceleration at this instant.
// Maths: the safety barrier certificates of Wang, Ames and Egerstedt ("Safety barrier
// certificates for collision-free multirobot systems", IEEE T-RO 33(3), 2017): h = sqrt(2 A
// (d - D)) + n.(v - w) >= 0 says the closing speed can still be braked away at A before the gap
// d - D is used up, and dh/dt >= -gain h keeps it so. Passive safety towards people follows
// Bouraine, Fraichard and Salhi ("Provably safe navigation for mobile robots with limited
// field-of-views in dynamic environments", Autonomous Robots 32, 2012): the robot must be able to
// stop before a person who keeps coming, accelerating at a bounded rate, can reach it.
#pragma once

#include <Eigen/Core>

#include "control_agents/halfspace_projection.hpp"

namespace lf::control {

// The robot and the thing it keeps clear of, at this instant.
struct BarrierGeometry {
  Eigen::Vector3d position;        // the robot's centre
  Eigen::Vector3d velocity;        // the robot's velocity
  Eigen::Vector3d point;           // the other's centre (robots) or nearest surface point
  Eigen::Vector3d point_velocity;  // how fast that point moves
  double clearance = 0;            // the distance from `point` the robot's centre must keep
  // The point is the nearest of a surface and slides along it as the robot moves: the surface
  // is taken as the plane there, so moving along it gains no distance (for convex solids and
  // the walls of a room that errs on the safe side). Otherwise the point is a centre (of a
  // robot, a sphere or a cylinder's axis), from which moving sideways does gain distance.
  bool slides = false;
  // m/s the other's speed towards the robot may be above what point_velocity says (it was seen
  // a while ago and may have turned since): passive safety assumes the worst.
  double speed_uncertainty = 0;
  // s before a commanded acceleration takes effect (the robot's attitude or wheel response):
  // while closing in, the gap shrinks by that much more before braking begins.
  double response_lag = 0;
};

// Below this gap the square root is continued by its tangent, so that inside the clearance the
// barrier turns negative and pushes the robot out, with bounded gains instead of a division by
// zero.
inline constexpr double kMinimumBarrierGap = 0.005;  // m

// The relative braking barrier. `braking` is the deceleration A that the pair brakes at together
// (the robot's own for an obstacle, the sum of both for two robots); the robot takes `share` of
// the work (1 alone, its braking over the sum for a pair of robots, as in Wang et al.). The other
// side may accelerate against it by up to `disturbance` (m/s^2, 0 for robots and surfaces).
HalfSpace relative_braking_barrier(const BarrierGeometry& geometry, double braking, double share,
                                   double disturbance, double gain);

struct PassiveSafety {
  double braking = 0;        // m/s^2 the robot brakes at
  double disturbance = 0;    // m/s^2 the obstacle may accelerate towards the robot by
  double stopped_speed = 0;  // m/s towards it still allowed at contact
  double lag = 0;            // s before a command takes effect (the robot's response)
  // The obstacle may head straight at the robot at any moment at the speed it has now (a person
  // turning on the spot), so its closing speed is taken as that whole speed, whichever way it
  // walks; otherwise as its velocity's part towards the robot, turning at `disturbance` at most.
  bool turns_at_once = false;
};

// The passive-safety barrier towards an uncontrolled moving obstacle (a person): the robot's own
// speed towards it, s, stays below the largest s from which braking (after the lag) stops the
// robot before the obstacle, closing in at its speed now and accelerating by up to the
// disturbance, can reach it; plus the stopped speed, the approach still allowed at contact.
HalfSpace passive_braking_barrier(const BarrierGeometry& geometry, const PassiveSafety& passive,
                                  double gain);

// The barrier value h of relative_braking_barrier (m/s; >= 0 is safe), for tests and reports.
double relative_barrier_value(const BarrierGeometry& geometry, double braking);

}  // namespace lf::control
