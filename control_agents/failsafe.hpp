// Failsafes of one agent: pose timeout, stale or finished plans, and the status they give.
// Maths: none beyond an open-loop descent ramp (level attitude, bounded vertical acceleration).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct FailsafeOptions {
  // s without a new pose arriving (or with the newest older than pose_timeout): the robot is
  // blind, stops tracking and brakes on dead reckoning. Well above the motion capture's period,
  // and judged by arrival, so that a steady latency does not count.
  double blind_after = 0.15;
  // m/s^2 by which a blind robot's true acceleration may differ from what its commands give
  // (drag, gusts, the attitude model): its reported place is uncertain by half this times the
  // square of the time since its last pose, up to max_reckoning_uncertainty (m).
  double reckoning_drift = 0.3;
  double max_reckoning_uncertainty = 1.0;
  // s: a pose older than this is not used to control; a blind multirotor that has gone this
  // long without a new pose lands (lowers its hold point at descent_speed).
  double pose_timeout = 0.5;
  double descent_speed = 0.3;         // m/s, multirotor descent when blind or landing
  double descent_acceleration = 1.0;  // m/s^2, to reach the descent speed
  double stale_plan_age = 1.0;        // s: a plan that ended this long before it arrived is stale
  // s a multirotor hovers after the server fell silent before it lands (descends to
  // landing_height under control, its safety filter still on).
  double land_after = 10.0;
  double landing_height = 0.0;  // m, z of a landed multirotor's centre
};

// No pose yet, or the newest is older than the timeout at now.
bool pose_is_stale(std::optional<fleet::TimeNs> newest_pose, fleet::TimeNs now,
                   const FailsafeOptions& options);

// A plan ending at plan_end, arriving at now, is stale: it is not followed, the robot holds.
bool plan_is_stale(fleet::TimeNs plan_end, fleet::TimeNs now, const FailsafeOptions& options);

struct StatusInputs {
  bool pose_fresh = false;
  bool server_silent = false;
  bool has_plan = false;
  bool plan_stale = false;
  bool plan_finished = false;
};

// failsafe without a fresh pose or while the server is silent; else idle without a plan; holding
// once it is stale or finished.
fleet::AgentStatus select_status(const StatusInputs& inputs);

// Vertical acceleration of a multirotor that has never had a pose: from the vertical velocity at
// entry to -descent_speed at descent_acceleration, then zero (open loop, level).
class DescentProfile {
 public:
  explicit DescentProfile(const FailsafeOptions& options);

  void begin(fleet::TimeNs t, double vertical_velocity);
  double vertical_acceleration(fleet::TimeNs t) const;

 private:
  FailsafeOptions options_;
  fleet::TimeNs start_ = 0;
  double ramp_duration_ = 0;  // s
  double ramp_sign_ = 0;
};

}  // namespace lf::control
