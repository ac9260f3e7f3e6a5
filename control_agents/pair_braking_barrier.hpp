// The barrier between two robots that the planner's plans also keep: if both brake to rest now
// (each along its own velocity, after a response lag), their centres stay at least the clearance
// apart. Its value is that least distance minus the clearance, in metres, found exactly over the
// pair's piecewise-quadratic braking motions.
// Maths: passive safety as an inevitable-collision-state test (Fraichard and Asama, Advanced
// Robotics 18(10), 2004), used as a control barrier function whose backup is braking (Gurriet,
// Mote, Ames and Feron, "An online approach to active set invariance", IEEE CDC 2018). Each robot
// keeps its share of dh/dt >= -gain h measured against braking, so braking always satisfies it and
// the pair's shares add up to the whole condition.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control_agents/halfspace_projection.hpp"

namespace lf::control {

// A robot as the pair barrier sees it: where it is, how fast it goes, how hard it brakes, and
// how its acceleration follows a command: as a first-order lag, da/dt = (command - a) / lag.
struct BrakingBody {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double braking = 0;  // m/s^2, > 0
  double lag = 0;      // s it goes on at its acceleration now before its braking begins
  // m/s^2: its acceleration now, kept through the lag. A robot accelerating towards a wall at
  // low speed gains speed before it can brake, which coasting at its velocity would not show.
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

struct PairBraking {
  double margin = 0;  // m: least distance of the two braking motions minus the clearance
  // d margin / d velocity (s), for the robot and for the other.
  Eigen::Vector3d by_own_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d by_other_velocity = Eigen::Vector3d::Zero();
  // d margin/dt per unit of command (s), for the robot and for the other: what a command buys
  // through the lag, (d margin / d acceleration) / lag; without a lag, by_*_velocity.
  Eigen::Vector3d by_own_command = Eigen::Vector3d::Zero();
  Eigen::Vector3d by_other_command = Eigen::Vector3d::Zero();
  // d margin / dt from the motion alone (m/s), with the commands at 0: the drift term. Its
  // derivative along the lagged dynamics is drift + by_own_command . u + by_other_command . u'.
  double drift = 0;
};

// The margin and its derivatives. The motions are compared from 10 ms on (one control step), as
// nothing the robot does changes where it is sooner; of equal closest points the latest is taken,
// so that two robots at rest inside each other's clearance see which way is out.
PairBraking pair_braking(const BrakingBody& robot, const BrakingBody& other, double clearance);

// The same for a surface through `point`, the robot's nearest point of it, taken as the plane
// there: the braking motion's least distance along the normal from `point` to the robot.
PairBraking surface_braking(const BrakingBody& robot, const Eigen::Vector3d& point,
                            double clearance);

// The same for a box: the braking motion's least distance to the box itself (Eigen's exterior
// distance, 0 inside), so a robot turning round a box's corner is not held off by the plane of
// its nearest face.
PairBraking box_braking(const BrakingBody& robot, const Eigen::AlignedBox3d& box, double clearance);

struct PairBarrierOptions {
  double clearance = 0;  // m, r_i + r_j (plus margins)
  double share = 0.5;    // the robot's share of the pair's allowance, in [0, 1]
  double gain = 0;       // 1/s: dh/dt >= -gain h
  // Ask no more of the robot than braking does (the stage in which only its own motion counts).
  bool at_most_braking = false;
};

// The robot's share as a half-space on its command a:
//   g . a >= g . b - share (gain h + drift + g . b + g_other . b_other)
// where b is braking at the robot's rate along its velocity after the lag, b_other the other's,
// and g, g_other the derivatives by command above. Below a margin of 0 (inside the clearance) the
// demand is capped at half the robot's braking along g, so that a robot pushed in is pushed out at
// a bounded rate.
HalfSpace pair_braking_barrier(const BrakingBody& robot, const BrakingBody& other,
                               const PairBarrierOptions& options);
// The same from the pair's braking already found (pair_braking with options.clearance), for a
// caller that asks for more than one share of one pair.
HalfSpace pair_braking_barrier(const PairBraking& pair, const BrakingBody& robot,
                               const BrakingBody& other, const PairBarrierOptions& options);

// The box's barrier, all of it the robot's (the share is ignored).
HalfSpace box_braking_barrier(const BrakingBody& robot, const Eigen::AlignedBox3d& box,
                              const PairBarrierOptions& options);

// The surface's barrier, all of it the robot's (the share is ignored).
HalfSpace surface_braking_barrier(const BrakingBody& robot, const Eigen::Vector3d& point,
                                  const PairBarrierOptions& options);

}  // namespace lf::control
