// The continuous reference p(t), v(t), a(t) a robot tracks: its plan's own curve
// (fleet_api/plan_path.hpp, the planner's definition, so the robot flies what the planner checked),
// or a hold point. Maths: a switch from one reference to another is blended by a cubic Hermite
// offset that starts at the difference in position and velocity and fades to zero, so both stay
// continuous.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "fleet_api/plan_path.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct ReferenceOptions {
  // s: the shortest blend from the old reference to a new one (0: only as long as the
  // difference needs, by blend_acceleration).
  double switch_blend_time = 0.5;
  // m/s^2: a blend lasts long enough that it asks about this much acceleration to close the
  // difference (a new plan that starts where the old one was needs none).
  double blend_acceleration = 1.0;
};

struct ReferenceState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

class ReferenceTrajectory {
 public:
  explicit ReferenceTrajectory(const ReferenceOptions& options = {});

  // Starts at rest at `position`, holding it unless a plan is being followed.
  void start(fleet::TimeNs t, const Eigen::Vector3d& position);
  // Starts again from a given state at t, keeping the target (e.g. from the estimate after a
  // failsafe, so the robot is not yanked back to where the reference went meanwhile).
  void restart(fleet::TimeNs t, const ReferenceState& state);
  bool started() const { return time_.has_value(); }

  void follow(const fleet::PlanMessage& plan);  // plan must be valid (plan_validation.hpp)
  void hold(const Eigen::Vector3d& point);
  // Holds where the reference comes to rest, braking from its velocity now.
  void hold_here();
  bool following_plan() const { return following_plan_; }

  // Advances to now (not backwards) and returns the reference there.
  const ReferenceState& advance(fleet::TimeNs now);
  // The reference's acceleration `lead` seconds after the current time (a blend's part at the
  // current time): a feedforward ahead by the robot's response time arrives on time.
  Eigen::Vector3d acceleration_ahead(double lead) const;
  const ReferenceState& current() const { return state_; }

 private:
  ReferenceState target_at(fleet::TimeNs t) const;
  // After changing the target at the current time: blend from the state there to it, over
  // `duration` seconds when positive, else as long as blend_acceleration asks.
  void begin_blend(double duration = 0);

  ReferenceOptions options_;
  fleet::PlanPath path_;
  bool following_plan_ = false;
  Eigen::Vector3d hold_point_ = Eigen::Vector3d::Zero();
  struct Blend {
    fleet::TimeNs start = 0;
    double duration = 0;  // s; 0: none
    Eigen::Vector3d position_offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_offset = Eigen::Vector3d::Zero();
  } blend_;
  std::optional<fleet::TimeNs> time_;
  ReferenceState state_;
};

}  // namespace lf::control
