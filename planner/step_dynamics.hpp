// What a robot can do in one plan step: travel at most d, and change its velocity by at most
// a_max dt, that is |w_{k+1} - 2 w_k + w_{k-1}| <= a_max dt^2 (a double integrator with bounded
// acceleration, sampled every step). With world/plan_reference.hpp's meaning of a plan, that bound
// is exactly |acceleration| <= a_max along the flown reference.
#pragma once

#include <cmath>
#include <limits>

#include "planner/instance.hpp"

namespace lf::planner {

// m/s^2 a plan may ask of each kind of robot when its fleet file does not say: about half of
// what the controllers can give (6 m/s^2 for a multirotor's regulator, 2 m/s^2 for a ground
// robot's drive), leaving the rest for feedback on the tracking error.
constexpr double kMultirotorMaxAcceleration = 3.0;
constexpr double kGroundMaxAcceleration = 1.5;
constexpr double default_max_acceleration(bool ground) {
  return ground ? kGroundMaxAcceleration : kMultirotorMaxAcceleration;
}

// m/s^2 a plan may ask of agents of `kind`: the instance's limit for that kind when it gives one,
// else max_acceleration for the workspace's kind; for the other kind its default, or 0 when the
// instance is kinematic (max_acceleration 0), so that a kinematic instance stays kinematic.
double max_acceleration_of(const Instance& instance, RobotKind kind);

struct StepDynamics {
  double step_length = 0;  // d, metres per step
  // a_max dt^2 in metres: the most a step may differ from coasting on. Infinite: kinematic steps,
  // which may turn or stop at once.
  double max_change = std::numeric_limits<double>::infinity();

  // From the instance's travel distance, step duration and acceleration limit.
  static StepDynamics of(const Instance& instance);
  // Agent `agent`'s: its own step d_i and its kind's limit. In a fleet where some agent's
  // acceleration is limited, a kinematic agent's changes are bounded by 2 d_i, which no step of
  // at most d_i after one of at most d_i exceeds: limited in form, kinematic in effect.
  static StepDynamics of(const Instance& instance, std::size_t agent);
  bool limited() const { return std::isfinite(max_change); }

  // The step after `here` that comes closest to `toward` within the acceleration bound: coasting
  // on, then turned towards it by at most max_change. Never longer than d when both the last step
  // and the wanted one are at most d long (the step is a point of the segment between them).
  Vec3 steer(const Vec3& previous, const Vec3& here, const Vec3& toward) const;
  // The step that brakes hardest: towards standing still.
  Vec3 brake(const Vec3& previous, const Vec3& here) const { return steer(previous, here, here); }
  bool feasible(const Vec3& previous, const Vec3& here, const Vec3& next) const;
  // Slow enough to stop at `here` in the next step.
  bool stoppable(const Vec3& previous, const Vec3& here) const {
    return !limited() || (here - previous).norm() <= max_change * (1 + 1e-9);
  }
  // Distance still covered after a step of `length` when braking at the limit from then on.
  double stopping_distance(double length) const;
  // The longest step from which the robot can still stop within `distance` (this step included).
  double arrival_step(double distance) const;
  // The point before the start that gives a robot its velocity there (metres per second).
  Vec3 previous_of(const Vec3& start, const Vec3& velocity, double step_duration) const;
};

}  // namespace lf::planner
