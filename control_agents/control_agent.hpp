// One robot's controller: estimator, reference, LQR, flatness map or velocity command, failsafes.
// Maths: Freyja's LQG loop of the LF paper: u = -K x + k_ff a_ref, mapped to the robot's inputs.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "control_agents/agent_parameters.hpp"
#include "control_agents/dead_reckoning.hpp"
#include "control_agents/disturbance_observer.hpp"
#include "control_agents/failsafe.hpp"
#include "control_agents/flatness_map.hpp"
#include "control_agents/latency_predictor.hpp"
#include "control_agents/lqr_regulator.hpp"
#include "control_agents/reference_trajectory.hpp"
#include "control_agents/safety_filter.hpp"
#include "control_agents/state_estimator.hpp"
#include "control_agents/velocity_integrator.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct PlanDecision {
  bool accepted = false;
  std::string reason;  // why it was ignored, or a note on an accepted one (e.g. stale: holding)
};

// Not thread-safe: the wrapper calls on_pose, on_plan and step from one thread (or serialises).
// Times are the fleet clock; in lock-step simulation `now` is the newest pose stamp.
class ControlAgent {
 public:
  // Throws std::invalid_argument when parameter_problem() or the LQR design reports a problem.
  ControlAgent(std::string robot, const AgentParameters& parameters);

  // False when ignored: another robot's pose, a non-finite one, or one too far out of order.
  bool on_pose(const fleet::Pose& pose);
  // Ignores another robot's plan, one without waypoints, with non-finite numbers, or not newer
  // than the current one. A stale plan (ended long before it arrived) is taken but held.
  PlanDecision on_plan(const fleet::PlanMessage& plan);
  // The command for now, its acceleration kept clear of `surroundings` by the safety filter
  // (safety_filter.hpp); call at the loop rate.
  fleet::Command step(fleet::TimeNs now, std::span<const SafetyObject> surroundings = {});
  // The server fell silent: the plan is dropped, the robot brakes to a stop where it is and
  // reports failsafe, and a multirotor lands after failsafe.land_after. Repeated calls are no-ops.
  void on_server_silent(fleet::TimeNs now);
  // The server is heard again: the robot holds where it stopped until it sends a plan.
  void on_server_heard();
  bool server_silent() const { return server_silent_since_.has_value(); }
  // A multirotor descending to land, after the server fell silent or while blind (its floor is
  // not kept clear).
  bool landing() const { return landing_since_.has_value() || blind_landing_since_.has_value(); }
  // No new pose has arrived for failsafe.blind_after, or the newest is older than pose_timeout:
  // the robot brakes and holds on dead reckoning, and its state is that reckoning.
  bool blind_at(fleet::TimeNs now) const;
  // What the safety filter did at the last step.
  const SafetyOutcome& last_safety() const { return last_safety_; }
  // The estimate at now, the status at now and the tracking error of the last step.
  fleet::RobotState state(fleet::TimeNs now) const;

  const std::string& robot() const { return robot_; }
  const AgentParameters& parameters() const { return parameters_; }
  const GainMatrix& gain() const { return regulator_.gain(); }
  const ReferenceState& reference() const { return reference_.current(); }
  const std::string& last_plan_rejection() const { return last_plan_rejection_; }
  Eigen::Vector3d disturbance_estimate(fleet::TimeNs now) const { return observer_.bias(now); }

 private:
  struct ActivePlan {
    std::uint64_t id = 0;
    fleet::TimeNs end = 0;
    bool stale = false;
  };

  fleet::AgentStatus status_at(fleet::TimeNs now) const;
  double step_interval(fleet::TimeNs now) const;
  void note_time(fleet::TimeNs t);
  void failsafe_step(fleet::TimeNs now, double dt, fleet::Command& command);
  void blind_step(fleet::TimeNs now, double dt, double period,
                  std::span<const SafetyObject> surroundings, fleet::Command& command);
  ControlInput blind_control(fleet::TimeNs now, const EstimatedState& reckoned, double period);
  // Carries the dead reckoning on from now with the command just given; restarts it from the
  // estimate when a new pose has come in.
  void reckon(fleet::TimeNs now, const EstimatedState& estimate, double period,
              const Eigen::Vector3d& bias, const fleet::Command& command);
  void prepare_reference(fleet::TimeNs now, const EstimatedState& estimate, bool resuming);
  void update_observer(fleet::TimeNs now, const EstimatedState& estimate, double dt, bool resuming);
  ControlInput regulate(const EstimatedState& estimate, const ReferenceState& reference) const;
  // The braking acceleration while stopping after the server fell silent, else none (the
  // reference holds the stop, or lowers it to land).
  std::optional<Eigen::Vector3d> after_server_silence(fleet::TimeNs now,
                                                      const EstimatedState& estimate,
                                                      double period);
  // m/s^2 the airframe's modelled drag gives at `velocity` (multirotor).
  Eigen::Vector3d drag_acceleration(const Eigen::Vector3d& velocity) const;
  void multirotor_command(const EstimatedState& estimate, const ControlInput& u,
                          const Eigen::Vector3d& bias, fleet::Command& command);
  void ground_command(const EstimatedState& estimate, const ControlInput& u, double dt,
                      fleet::Command& command);
  double tracking_error(const EstimatedState& estimate, const ReferenceState& reference) const;
  // The estimate at now: the newest pose's, carried to now on the commands' accelerations.
  EstimatedState estimate_now(fleet::TimeNs now) const;

  std::string robot_;
  AgentParameters parameters_;
  LqrRegulator regulator_;
  FlatnessMap flatness_;
  VelocityIntegrator integrator_;
  PoseEstimator estimator_;
  DisturbanceObserver observer_;
  ReferenceTrajectory reference_;
  DescentProfile descent_;
  DeadReckoning reckoning_;
  LatencyPredictor latency_;  // the model's accelerations, to carry poses over their latency
  AttitudeResponse attitude_response_;
  SafetyFilter safety_;
  SafetyOutcome last_safety_;

  std::optional<ActivePlan> plan_;
  std::string last_plan_rejection_;
  std::optional<fleet::TimeNs> last_step_;
  std::optional<fleet::TimeNs> latest_time_;  // newest of step times and pose stamps
  // When the newest pose came in (latest_time_ then), and the pose the reckoning started from.
  std::optional<fleet::TimeNs> pose_arrival_;
  std::optional<fleet::TimeNs> reckoned_from_;
  bool blind_stopping_ = true;  // blind and braking, not yet stopped
  Eigen::Vector3d blind_hold_ = Eigen::Vector3d::Zero();
  std::optional<fleet::TimeNs> blind_landing_since_;
  bool in_failsafe_ = false;
  std::optional<fleet::TimeNs> server_silent_since_;
  bool stopping_ = false;  // braking after the server fell silent, not yet stopped
  Eigen::Vector3d stop_point_ = Eigen::Vector3d::Zero();
  std::optional<fleet::TimeNs> landing_since_;
  Eigen::Vector3d last_model_acceleration_ = Eigen::Vector3d::Zero();
  // The disturbance observer updates only on new poses: the newest it has seen, and the model's
  // velocity change and time since then.
  std::optional<fleet::TimeNs> observed_pose_;
  Eigen::Vector3d unobserved_dv_ = Eigen::Vector3d::Zero();
  double unobserved_dt_ = 0;
  double tracking_error_ = 0;
};

}  // namespace lf::control
