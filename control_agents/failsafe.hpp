// Failsafes of one agent: pose timeout, stale or finished plans, and the status they give.
// Maths: none beyond an open-loop descent ramp (level attitude, bounded vertical acceleration).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct FailsafeOptions {
  double pose_timeout = 0.5;          // s: a newer pose than this is needed to control
  double descent_speed = 0.3;         // m/s, multirotor descent without pose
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

std::string to_string(fleet::AgentStatus status);

// Vertical acceleration without pose: from the vertical velocity at entry to -descent_speed at
// descent_acceleration, then zero (open loop: the estimate is not trusted any more).
// Horizontal acceleration without pose: braking the horizontal velocity at entry at `braking`,
// open loop, until it would be gone, then zero (level). A multirotor held level keeps drifting
// at whatever speed it had; braking on the last estimate stops most of it.
class OpenLoopBraking {
 public:
  // Speeds below `ignored_speed` at entry are not braked (a hovering robot stays level).
  void begin(fleet::TimeNs t, const Eigen::Vector2d& velocity, double braking,
             double ignored_speed);
  Eigen::Vector2d acceleration(fleet::TimeNs t) const;

 private:
  fleet::TimeNs start_ = 0;
  Eigen::Vector2d direction_ = Eigen::Vector2d::Zero();
  double braking_ = 0;
  double duration_ = 0;  // s
};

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
