#include "control_agents/control_agent.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "control_agents/angles.hpp"
#include "control_agents/plan_validation.hpp"
#include "fleet_api/plan_path.hpp"

namespace lf::control {
namespace {

const AgentParameters& checked(const AgentParameters& parameters) {
  if (const std::string problem = parameter_problem(parameters); !problem.empty())
    throw std::invalid_argument(std::string("control agent parameters: ").append(problem));
  return parameters;
}

LqrRegulator designed_regulator(const AgentParameters& parameters) {
  const LqrDesign design = design_lqr(1 / parameters.loop_rate_hz, parameters.q, parameters.r);
  if (!design.ok)
    throw std::invalid_argument(std::string("control agent LQR design: ").append(design.message));
  return LqrRegulator(design.gain, parameters.feedforward_gain);
}

Eigen::Vector3d limit_norm(const Eigen::Vector3d& v, double max_norm) {
  const double norm = v.norm();
  return norm > max_norm ? Eigen::Vector3d(v * (max_norm / norm)) : v;
}

bool finite_pose(const fleet::Pose& pose) {
  return pose.position.allFinite() && pose.orientation.coeffs().allFinite() &&
         pose.orientation.coeffs().norm() > 1e-6;
}

// No fleet spans 100 km: a coordinate beyond it is garbage, whatever sent it.
constexpr double kMaxCoordinate = 1e5;
// How far ahead of the agent's own clock (its last step) a pose may be stamped: motion capture
// stamps what it saw, which is never in the future. One such pose would otherwise become the
// estimator's newest and make every real pose after it too late.
constexpr fleet::TimeNs kMaxPoseLead = 1'000'000'000;

}  // namespace

ControlAgent::ControlAgent(std::string robot, const AgentParameters& parameters)
    : robot_(std::move(robot)),
      parameters_(checked(parameters)),
      regulator_(designed_regulator(parameters)),
      flatness_(parameters.mass, parameters.flatness),
      integrator_(parameters.ground),
      estimator_(parameters.estimator),
      observer_(parameters.disturbance),
      reference_(parameters.reference),
      descent_(parameters.failsafe),
      attitude_response_(parameters.attitude_time_constant),
      safety_(parameters.safety, parameters.kind == fleet::RobotKind::ground) {}

void ControlAgent::note_time(fleet::TimeNs t) {
  latest_time_ = latest_time_ ? std::max(*latest_time_, t) : t;
}

bool ControlAgent::on_pose(const fleet::Pose& pose) {
  if (pose.robot != robot_ || !finite_pose(pose)) return false;
  if (pose.position.cwiseAbs().maxCoeff() > kMaxCoordinate) return false;
  if (last_step_ && pose.stamp > *last_step_ + kMaxPoseLead) return false;
  const std::optional<fleet::TimeNs> newest = estimator_.newest_stamp();
  const PoseUse use =
      estimator_.add_pose(pose.stamp, pose.position, yaw_from_quaternion(pose.orientation));
  if (use == PoseUse::dropped_too_late) return false;
  note_time(pose.stamp);
  if (estimator_.newest_stamp() != newest) pose_arrival_ = latest_time_;
  return true;
}

PlanDecision ControlAgent::on_plan(const fleet::PlanMessage& plan) {
  if (server_silent_since_) {
    last_plan_rejection_ = "the server is silent: waiting for its heartbeat";
    return {false, last_plan_rejection_};
  }
  const std::optional<std::uint64_t> current =
      plan_ ? std::optional<std::uint64_t>(plan_->id) : std::nullopt;
  if (std::string rejection = plan_rejection(plan, robot_, current, latest_time_); !rejection.empty()) {
    last_plan_rejection_ = rejection;
    return {false, std::move(rejection)};
  }
  const fleet::TimeNs end = plan_rest_time(plan);
  const bool stale = latest_time_ && plan_is_stale(end, *latest_time_, parameters_.failsafe);
  plan_ = ActivePlan{plan.plan_id, end, stale};
  if (!stale) {
    reference_.follow(plan);
    return {true, {}};
  }
  // Chasing the end of a plan the fleet has long moved past could cross others' paths.
  reference_.hold_here();
  return {true, std::string("plan ")
                    .append(std::to_string(plan.plan_id))
                    .append(" is stale (ended ")
                    .append(std::to_string(fleet::seconds(*latest_time_ - end)))
                    .append(" s before it arrived): holding")};
}

fleet::AgentStatus ControlAgent::status_at(fleet::TimeNs now) const {
  return select_status({.pose_fresh = !blind_at(now),
                        .server_silent = server_silent_since_.has_value(),
                        .has_plan = plan_.has_value(),
                        .plan_stale = plan_ && plan_->stale,
                        .plan_finished = plan_ && now > plan_->end});
}

bool ControlAgent::blind_at(fleet::TimeNs now) const {
  const FailsafeOptions& f = parameters_.failsafe;
  return !pose_arrival_ || fleet::seconds(now - *pose_arrival_) > f.blind_after ||
         pose_is_stale(estimator_.newest_stamp(), now, f);
}

double ControlAgent::step_interval(fleet::TimeNs now) const {
  if (!last_step_) return 1 / parameters_.loop_rate_hz;
  return std::max(0.0, fleet::seconds(now - *last_step_));
}

void ControlAgent::on_server_silent(fleet::TimeNs now) {
  if (server_silent_since_) return;
  server_silent_since_ = now;
  stopping_ = true;
  // A restarted server may count its plans from 1 again: any plan it sends is taken.
  plan_.reset();
}

void ControlAgent::on_server_heard() {
  server_silent_since_.reset();
  landing_since_.reset();
  stopping_ = false;
}

// Below this speed a robot braking after the server fell silent has stopped and holds there:
// above the estimate's noise, and the hold point's LQR takes what is left.
constexpr double kStoppedSpeed = 0.1;  // m/s

// While stopping: the safety filter's braking at the limit, easing off near standstill as its
// fallback does (none once stopped, and the robot then holds where it stopped); a multirotor
// then lowers its hold point at the descent speed until it has landed.
std::optional<Eigen::Vector3d> ControlAgent::after_server_silence(fleet::TimeNs now,
                                                                  const EstimatedState& estimate,
                                                                  double period) {
  Eigen::Vector3d velocity = estimate.velocity;
  if (parameters_.kind == fleet::RobotKind::ground) velocity.z() = 0;
  if (stopping_ && velocity.norm() > kStoppedSpeed)
    return safety_.braking_acceleration(velocity, period);
  if (stopping_) {
    stopping_ = false;
    stop_point_ = estimate.position;
    // Hold first: restarting then clears the slide from the old plan's target to the new one.
    reference_.hold(stop_point_);
    reference_.restart(now, {estimate.position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  }
  const FailsafeOptions& f = parameters_.failsafe;
  if (parameters_.kind != fleet::RobotKind::multirotor ||
      fleet::seconds(now - *server_silent_since_) < f.land_after)
    return std::nullopt;
  if (!landing_since_) landing_since_ = now;
  const double lowered = f.descent_speed * fleet::seconds(now - *landing_since_);
  Eigen::Vector3d target = stop_point_;
  target.z() = std::max(f.landing_height, stop_point_.z() - lowered);
  reference_.hold(target);
  return std::nullopt;
}

fleet::Command ControlAgent::step(fleet::TimeNs now, std::span<const SafetyObject> surroundings) {
  const double dt = step_interval(now);
  last_step_ = now;
  note_time(now);
  fleet::Command command;
  command.robot = robot_;
  command.stamp = now;
  command.kind = parameters_.kind;
  const double period = std::max(dt, 1 / parameters_.loop_rate_hz);
  if (blind_at(now)) {
    if (reckoning_.started())
      blind_step(now, dt, period, surroundings, command);
    else
      failsafe_step(now, dt, command);  // never seen: nothing to reckon from
    return command;
  }
  const bool resuming = std::exchange(in_failsafe_, false);
  if (resuming) latency_.clear();  // the commands while blind or unseen are not the robot's motion
  const EstimatedState measured = estimator_.estimate_at(now);
  const EstimatedState estimate = estimate_now(now);
  if (resuming) {
    blind_stopping_ = true;
    blind_landing_since_.reset();
    // Blind while the server was silent: stop again where the robot really is.
    if (server_silent_since_) stopping_ = true;
  }
  prepare_reference(now, estimate, resuming);
  std::optional<Eigen::Vector3d> braking;
  if (server_silent_since_) braking = after_server_silence(now, estimate, period);
  ReferenceState reference = reference_.advance(now);
  // The feedforward leads by the robot's response time: roll and pitch, or the wheels, follow a
  // command as a first-order lag, so the acceleration asked for now is had a lag later.
  reference.acceleration = reference_.acceleration_ahead(
      parameters_.kind == fleet::RobotKind::multirotor ? parameters_.attitude_time_constant
                                                       : parameters_.ground.velocity_time_constant);
  // The observer learns what the model misses: it must see the filter's own estimate, not one
  // carried on that model.
  update_observer(now, measured, dt, resuming);
  ControlInput u = regulate(estimate, reference);
  if (braking) u.head<3>() = *braking;
  last_safety_ =
      safety_.filter(estimate.position, estimate.velocity, u.head<3>(), surroundings, period);
  u.head<3>() = last_safety_.acceleration;
  if (parameters_.kind == fleet::RobotKind::multirotor)
    multirotor_command(estimate, u, observer_.bias(now), command);
  else
    ground_command(estimate, u, dt, command);
  tracking_error_ = tracking_error(estimate, reference);
  reckon(now, estimate, period, observer_.bias(now), command);
  return command;
}

void ControlAgent::reckon(fleet::TimeNs now, const EstimatedState& estimate, double period,
                          const Eigen::Vector3d& bias, const fleet::Command& command) {
  if (estimator_.newest_stamp() != reckoned_from_) {
    reckoned_from_ = estimator_.newest_stamp();
    reckoning_.start(now, estimate);
  }
  if (parameters_.kind == fleet::RobotKind::multirotor) {
    // What the command gives on the model, plus the disturbance the observer has learnt.
    const Eigen::Vector3d model =
        attitude_response_.follow(command.attitude, period, estimate.yaw, flatness_.mass());
    const Eigen::Vector3d acceleration = model + drag_acceleration(estimate.velocity) + bias;
    reckoning_.command(now, acceleration);
    latency_.record(now, acceleration);
    return;
  }
  // A ground robot follows its velocity command: the reckoning reaches it over a period (braking
  // blind, the quickest stop), the latency's prediction as the wheels do, through their lag and
  // within their acceleration limit.
  const Eigen::Vector3d velocity(command.velocity.velocity.x(), command.velocity.velocity.y(), 0);
  reckoning_.command(now, (velocity - reckoning_.at(now).velocity) / period);
  const GroundLimits& wheels = parameters_.ground;
  const Eigen::Vector3d moving(estimate.velocity.x(), estimate.velocity.y(), 0);
  Eigen::Vector3d response = (velocity - moving) / std::max(wheels.velocity_time_constant, period);
  if (response.norm() > wheels.max_acceleration)
    response *= wheels.max_acceleration / response.norm();
  latency_.record(now, response);
}

EstimatedState ControlAgent::estimate_now(fleet::TimeNs now) const {
  EstimatedState estimate = estimator_.estimate_at(now);
  const std::optional<fleet::TimeNs> stamp = estimator_.newest_stamp();
  if (!parameters_.compensate_latency || !stamp || *stamp >= now) return estimate;
  const EstimatedState carried = latency_.predict(estimator_.estimate_at(*stamp), *stamp, now);
  estimate.position = carried.position;
  estimate.velocity = carried.velocity;
  estimate.acceleration = carried.acceleration;
  return estimate;
}

// Blind: the plan is kept for when poses return, but not tracked. The robot brakes on its dead
// reckoning with the filter still on, then holds where the reckoning stopped.
void ControlAgent::blind_step(fleet::TimeNs now, double dt, double period,
                              std::span<const SafetyObject> surroundings, fleet::Command& command) {
  in_failsafe_ = true;
  const EstimatedState reckoned = reckoning_.at(now);
  if (parameters_.kind == fleet::RobotKind::ground) {
    // Braking at the limit is the quickest stop, and wheels do not drift once stopped.
    command.velocity.velocity = integrator_.brake(dt);
    command.velocity.yaw_rate = 0;
    reckon(now, reckoned, period, Eigen::Vector3d::Zero(), command);
    return;
  }
  ControlInput u = blind_control(now, reckoned, period);
  last_safety_ =
      safety_.filter(reckoned.position, reckoned.velocity, u.head<3>(), surroundings, period);
  u.head<3>() = last_safety_.acceleration;
  u(3) = 0;  // the yaw is not seen either
  // The horizontal estimate is mostly drag learnt while moving, which a robot braking to a hover
  // loses: compensating it blind would push the robot on. The vertical one (thrust, mass) stays.
  const Eigen::Vector3d vertical_bias(0, 0, observer_.bias(now).z());
  multirotor_command(reckoned, u, vertical_bias, command);
  reckon(now, reckoned, period, vertical_bias, command);
}

// Braking at the limit, then holding where the reckoning stopped; once pose_timeout has passed
// without a new pose, the hold point is lowered at the descent speed (landing).
ControlInput ControlAgent::blind_control(fleet::TimeNs now, const EstimatedState& reckoned,
                                         double period) {
  if (blind_stopping_ && reckoned.velocity.norm() > kStoppedSpeed) {
    ControlInput u = ControlInput::Zero();
    u.head<3>() = safety_.braking_acceleration(reckoned.velocity, period);
    return u;
  }
  if (blind_stopping_) {
    blind_stopping_ = false;
    blind_hold_ = reckoned.position;
  }
  ReferenceState hold;
  hold.position = blind_hold_;
  const FailsafeOptions& f = parameters_.failsafe;
  if (fleet::seconds(now - *pose_arrival_) >= f.pose_timeout) {
    if (!blind_landing_since_) blind_landing_since_ = now;
    const double lowered = f.descent_speed * fleet::seconds(now - *blind_landing_since_);
    hold.position.z() = std::max(f.landing_height, blind_hold_.z() - lowered);
    if (hold.position.z() > f.landing_height) hold.velocity.z() = -f.descent_speed;
  }
  return regulate(reckoned, hold);
}

// No pose yet: level, descending slowly (a multirotor), or stopped (a ground robot).
void ControlAgent::failsafe_step(fleet::TimeNs now, double dt, fleet::Command& command) {
  if (!in_failsafe_) descent_.begin(now, 0);
  in_failsafe_ = true;
  if (parameters_.kind == fleet::RobotKind::ground) {
    command.velocity.velocity = integrator_.brake(dt);
    command.velocity.yaw_rate = 0;
    return;
  }
  const Eigen::Vector3d vertical_bias(0, 0, observer_.bias(now).z());
  const FlatnessOutput level = flatness_.attitude_for(
      Eigen::Vector3d(0, 0, descent_.vertical_acceleration(now)), vertical_bias, 0, 0);
  command.attitude = level.attitude;
  last_model_acceleration_ = level.model_acceleration;
}

void ControlAgent::prepare_reference(fleet::TimeNs now, const EstimatedState& estimate,
                                     bool resuming) {
  if (!reference_.started()) {
    reference_.start(now, estimate.position);
  } else if (resuming) {
    // Resume from where the robot is rather than where the reference went without it.
    reference_.restart(now, {estimate.position, estimate.velocity, Eigen::Vector3d::Zero()});
  }
}

void ControlAgent::update_observer(fleet::TimeNs now, const EstimatedState& estimate, double dt,
                                   bool resuming) {
  if (parameters_.kind != fleet::RobotKind::multirotor) return;
  if (!observer_.started() || resuming) {
    if (!observer_.started()) observer_.start(now, estimate.velocity);
    observer_.resynchronise(estimate.velocity);  // the open-loop descent taught it nothing
    observed_pose_ = estimator_.newest_stamp();
    unobserved_dv_.setZero();
    unobserved_dt_ = 0;
    return;
  }
  // Without a new pose the estimate is a prediction that knows nothing of the commands: updating
  // on it would read the commands' effect as a disturbance (while poses are lost, that winds the
  // bias up, and the failsafe's open-loop thrust inherits it). The model's part of the motion is
  // summed until the next pose and the update covers the whole interval.
  unobserved_dv_ += last_model_acceleration_ * dt;
  unobserved_dt_ += dt;
  if (estimator_.newest_stamp() == observed_pose_ || !(unobserved_dt_ > 0)) return;
  observer_.update(estimate.velocity, unobserved_dv_ / unobserved_dt_, unobserved_dt_);
  observed_pose_ = estimator_.newest_stamp();
  unobserved_dv_.setZero();
  unobserved_dt_ = 0;
}

ControlInput ControlAgent::regulate(const EstimatedState& estimate,
                                    const ReferenceState& reference) const {
  ErrorState error;
  error << estimate.position - reference.position, estimate.velocity - reference.velocity,
      wrap_angle(estimate.yaw - parameters_.reference_yaw);
  Eigen::Vector3d feedforward = reference.acceleration;
  if (parameters_.kind == fleet::RobotKind::ground) {  // planar: height is not controlled
    error(2) = error(5) = 0;
    feedforward.z() = 0;
  }
  ControlInput u = regulator_.control(error, feedforward);
  u.head<3>() = limit_norm(u.head<3>(), parameters_.max_acceleration);
  u(3) = std::clamp(u(3), -parameters_.max_yaw_rate, parameters_.max_yaw_rate);
  return u;
}

void ControlAgent::multirotor_command(const EstimatedState& estimate, const ControlInput& u,
                                      const Eigen::Vector3d& bias, fleet::Command& command) {
  // The drag is a known disturbance: the thrust flies against it, and the observer, comparing
  // the motion with the model's, learns only what the model leaves.
  const Eigen::Vector3d drag = drag_acceleration(estimate.velocity);
  const FlatnessOutput output =
      flatness_.attitude_for(u.head<3>(), bias + drag, estimate.yaw, u(3));
  command.attitude = output.attitude;
  last_model_acceleration_ = output.model_acceleration + drag;
}

Eigen::Vector3d ControlAgent::drag_acceleration(const Eigen::Vector3d& velocity) const {
  return -parameters_.drag_linear / parameters_.mass * velocity;
}

void ControlAgent::ground_command(const EstimatedState& estimate, const ControlInput& u, double dt,
                                  fleet::Command& command) {
  command.velocity.velocity = integrator_.step(u.head<2>(), estimate.velocity.head<2>(), dt);
  command.velocity.yaw_rate = u(3);
}

double ControlAgent::tracking_error(const EstimatedState& estimate,
                                    const ReferenceState& reference) const {
  const Eigen::Vector3d error = reference.position - estimate.position;
  return parameters_.kind == fleet::RobotKind::ground ? error.head<2>().norm() : error.norm();
}

fleet::RobotState ControlAgent::state(fleet::TimeNs now) const {
  fleet::RobotState state;
  state.robot = robot_;
  state.stamp = now;
  state.kind = parameters_.kind;
  const bool reckoned = blind_at(now) && reckoning_.started();
  const EstimatedState estimate = reckoned ? reckoning_.at(now) : estimate_now(now);
  state.position = estimate.position;
  state.velocity = estimate.velocity;
  state.acceleration = estimate.acceleration;
  state.yaw = estimate.yaw;
  state.status = status_at(now);
  state.tracking_error = tracking_error_;
  state.plan_id = plan_ ? plan_->id : 0;
  if (reckoned) {
    const FailsafeOptions& f = parameters_.failsafe;
    const double t = std::max(0.0, fleet::seconds(now - *pose_arrival_));
    state.position_uncertainty =
        std::min(f.max_reckoning_uncertainty, 0.5 * f.reckoning_drift * t * t);
  }
  return state;
}

}  // namespace lf::control
