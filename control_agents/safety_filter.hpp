// The agent's safety filter: at every control step the commanded acceleration is replaced by the
// closest one that keeps the robot clear of other robots, surfaces and people, whatever the plan.
// Maths: braking-distance barrier certificates (braking_barriers.hpp; Wang, Ames and Egerstedt,
// IEEE T-RO 2017) as linear constraints, the acceleration limits as a polytope inside the true
// limits, solved exactly as a small QP (halfspace_projection.hpp); when even that is infeasible,
// the robot keeps only the constraints on its own motion, and when even those contradict, it
// brakes at its limit (passive safety).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "control_agents/braking_barriers.hpp"
#include "control_agents/halfspace_projection.hpp"
#include "control_agents/pair_braking_barrier.hpp"

namespace lf::control {

struct SafetyOptions {
  bool enabled = true;
  // m/s^2 every barrier assumes the robot can brake at, along any direction: below the limits,
  // so that braking stays possible while the polytope also holds the command.
  double braking = 3.5;
  // m/s^2, the corners of the octagon that bounds the horizontal command; its faces are
  // cos(pi/8) of this away, and braking must fit inside.
  double horizontal_limit = 4.0;
  double up_limit = 4.0;    // m/s^2 above hover (multirotor)
  double down_limit = 3.5;  // m/s^2 below hover (multirotor): tilting stays within its limit
  // How fast a barrier h (m/s) may be used up: dh/dt >= -gain h^3 (Wang et al.). Lower is more
  // cautious: the robot slows sooner and is less often pressed into a corner where nothing
  // satisfies them all; higher leaves the plan alone until closer.
  double gain = 50.0;
  // 1/s: how fast the margin of a braking motion, towards a robot or a static obstacle, may be
  // used up: dh/dt >= -braking_gain h (pair_braking_barrier.hpp).
  double braking_gain = 50.0;
  // m the filter lets a robot's centre come within r_i + r_j of another's, or within r of an
  // obstacle: the planner keeps exactly that, so a plan flown a centimetre off would otherwise
  // be steered at every close pass. The envelopes hold up to it.
  double robot_tolerance = 0.01;
  double surface_tolerance = 0.01;
  // m beyond r_i + r_j kept between robots, and beyond r from surfaces and walls: none, as the
  // planner keeps exactly 2r and r. Any more and a plan through a gap of exactly 4r, between two
  // parked robots, could not be flown, and the planner would send the robot there for ever.
  double robot_margin = 0;
  double surface_margin = 0;
  double person_margin = 0.05;  // m beyond r kept from moving obstacles
  // m/s^2 a moving obstacle (a person) may change its velocity by, in any direction.
  double person_acceleration = 2.0;
  // A person may turn towards the robot at once, at the speed they walk (passive safety takes
  // their whole speed as closing in, not only its part towards the robot). Off, their velocity
  // turns at person_acceleration at most (docs/safety.md, "People who turn at once").
  bool person_turns_at_once = true;
  // m/s: the speed towards a person still allowed at contact (a stopped robot has 0; the ground
  // truth calls a contact the robot's fault above 0.1 m/s).
  double stopped_speed = 0.03;
  // s between a command and the robot's acceleration (attitude or wheel response), during which
  // it keeps closing in on a person.
  double response_lag = 0.1;
  // m: objects whose point is farther than this from the robot's centre are not constrained.
  double range = 2.5;
  // m/s the robot may not fly faster than (0: no limit). A robot held back far behind its
  // reference would otherwise race after it at the controller's full acceleration, through the
  // crowd that held it back, with braking distances the plans never allowed for.
  double max_speed = 0;
  // 1/s: how fast the speed may approach max_speed, dv/dt <= speed_gain (max_speed - |v|).
  double speed_gain = 10;
};

// Defaults for a kind: a multirotor brakes at 3.5 m/s^2 (the defaults above), a ground robot at
// 1.8 m/s^2 within its 2 m/s^2 limit.
SafetyOptions multirotor_safety_options();
SafetyOptions ground_safety_options();

enum class SafetyObjectKind {
  robot,    // another robot running this filter: each of the pair takes its share
  surface,  // a static surface point: an obstacle's or a wall's nearest point
  person,   // an uncontrolled moving obstacle: full responsibility and passive safety
};

// One thing to keep clear of, as the scene gives it: its nearest point to the robot (a robot's
// centre), that point's velocity, and how far from it the robot's centre must stay.
struct SafetyObject {
  SafetyObjectKind kind = SafetyObjectKind::surface;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double clearance = 0;  // r_i + r_j for robots, r_i otherwise (margins are added here)
  double braking = 0;    // robots: the other robot's braking, for the shares
  // The point is a surface's nearest and slides along it (BarrierGeometry::slides): walls,
  // boxes, map cells; not a centre or axis kept at a radius.
  bool slides = false;
  // m/s a person's speed towards the robot may exceed what `velocity` says (BarrierGeometry).
  double speed_uncertainty = 0;
  // Surfaces: the box `point` is the nearest point of, when known (a box obstacle, a map leaf):
  // the robot then keeps clear of the box, not only of the plane at that point.
  std::optional<Eigen::AlignedBox3d> box = std::nullopt;
  // The point is on an upright axis at the robot's height (a cylinder's, within its heights, a
  // pole's or a person's): only the distance across it counts. A point held fixed would let a
  // robot climbing or descending beside a pole count the height it gains as clearance.
  bool upright_axis = false;
};

enum class SafetyMode {
  unchanged,  // the command satisfied every constraint
  adjusted,   // the closest safe command replaced it
  // Not every constraint could hold (a robot pressed from two sides, a person closing in): only
  // those on the robot's own motion did, keeping clear of what it moves towards at its full
  // responsibility, and stopping for people.
  own_motion,
  braking,  // not even those hold: braking at the limit
  off,      // the filter is disabled
};

const char* to_string(SafetyMode mode);

struct SafetyOutcome {
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  SafetyMode mode = SafetyMode::unchanged;
  std::size_t constraints = 0;  // barrier constraints applied (limits not counted)
};

// The filter constrains at most this many objects, the first ones given: the scene passes the
// nearest first.
inline constexpr std::size_t kMaxSafetyObjects = 48;

class SafetyFilter {
 public:
  // `planar`: a ground robot, whose vertical acceleration is always 0.
  SafetyFilter(const SafetyOptions& options, bool planar);

  const SafetyOptions& options() const { return options_; }
  // The first invalid option and why, or empty.
  static std::string problem(const SafetyOptions& options, bool planar);

  // The acceleration closest to `desired` that keeps every barrier, for a robot at `position`
  // moving at `velocity`, held for the step `dt` (s). Not thread-safe: it keeps its constraint
  // buffer and the robot's acceleration now (its commands through the response lag), so one
  // filter serves one robot, called every control step.
  SafetyOutcome filter(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                       const Eigen::Vector3d& desired, std::span<const SafetyObject> objects,
                       double dt);

  // Braking at the limit: against the velocity, at the largest acceleration the polytope allows.
  Eigen::Vector3d braking_acceleration(const Eigen::Vector3d& velocity, double dt) const;

 private:
  // Which stage of the filter uses a barrier.
  enum class BarrierRole {
    always,        // surfaces, stopping for people, all of a pair's braking towards a robot
    robot_share,   // first stage: the robot's share of a pair's braking
    person_clear,  // first stage: keeping clear of a person, not only stopping
  };
  struct Barrier {
    HalfSpace constraint;
    BarrierRole role = BarrierRole::always;
  };

  void add_limits();
  // The speed limit as a barrier on the acceleration along the velocity.
  void add_speed_limit(const Eigen::Vector3d& velocity);
  void add_barriers(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                    std::span<const SafetyObject> objects);
  SafetyOutcome choose(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                       const Eigen::Vector3d& desired, std::span<const SafetyObject> objects,
                       double dt);
  void add_robot(const BarrierGeometry& g, const SafetyObject& object);
  void add_surface(const BarrierGeometry& g, const SafetyObject& object);
  // The robot as its braking barriers see it: with its acceleration now, through its lag;
  // `horizontal`, in the plane (g's heights are already left out).
  BrakingBody own_body(const BarrierGeometry& g, bool horizontal) const;
  // The stage's projection of target into `out`; false when its constraints contradict.
  bool solve(const Eigen::Vector3d& target, bool cooperative, Eigen::Vector3d& out);

  SafetyOptions options_;
  bool planar_;
  std::array<Barrier, 2 * kMaxSafetyObjects + 1> barriers_{};
  std::size_t barrier_count_ = 0;
  std::array<HalfSpace, 2 * kMaxSafetyObjects + 17> constraints_{};  // the limits first
  std::size_t limit_count_ = 0;
  // The robot's acceleration now: the filter's commands through the response lag.
  Eigen::Vector3d acceleration_now_ = Eigen::Vector3d::Zero();
};

}  // namespace lf::control
