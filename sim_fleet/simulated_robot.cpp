#include "sim_fleet/simulated_robot.hpp"

#include <cmath>

namespace lf::sim {
namespace {

std::variant<MultirotorModel, GroundRobotModel> make_model(const RobotSpec& spec,
                                                           const FleetConfig& config) {
  if (spec.kind == fleet::RobotKind::ground) {
    return GroundRobotModel(config.ground, spec.start, spec.start_yaw);
  }
  const double mismatch = spec.mass_mismatch.value_or(config.mass_mismatch);
  return MultirotorModel(config.multirotor, spec.nominal_mass, spec.nominal_mass * (1.0 + mismatch),
                         spec.start, spec.start_yaw);
}

// A NaN from a broken controller would poison the state for the rest of the run.
bool finite(const fleet::Command& command) {
  const fleet::AttitudeCommand& a = command.attitude;
  return std::isfinite(a.roll) && std::isfinite(a.pitch) && std::isfinite(a.yaw_rate) &&
         std::isfinite(a.thrust) && command.velocity.velocity.allFinite() &&
         std::isfinite(command.velocity.yaw_rate);
}

}  // namespace

SimulatedRobot::SimulatedRobot(const RobotSpec& spec, const FleetConfig& config)
    : spec_(spec),
      ground_command_timeout_(config.ground_command_timeout),
      model_(make_model(spec, config)) {
  command_.robot = spec.id;
  command_.kind = spec.kind;
  if (const auto* multirotor = std::get_if<MultirotorModel>(&model_)) {
    if (!multirotor->state().landed) command_.attitude.thrust = spec.nominal_mass * fleet::kGravity;
  }
}

bool SimulatedRobot::hold(const fleet::Command& command, fleet::TimeNs now) {
  if (command.kind != spec_.kind || !finite(command)) return false;
  command_ = command;
  command_received_ = now;
  return true;
}

fleet::VelocityCommand SimulatedRobot::ground_command(fleet::TimeNs now) const {
  // The chassis watchdog: with no fresh command it stops rather than driving on blind.
  const bool stale = command_received_ && now - *command_received_ > ground_command_timeout_;
  return stale ? fleet::VelocityCommand{} : command_.velocity;
}

void SimulatedRobot::step(double dt, fleet::TimeNs now, const Eigen::Vector3d& wind) {
  if (auto* multirotor = std::get_if<MultirotorModel>(&model_)) {
    multirotor->step(dt, command_.attitude, wind);
  } else {
    std::get<GroundRobotModel>(model_).step(dt, ground_command(now));
  }
}

Eigen::Vector3d SimulatedRobot::position() const {
  return std::visit([](const auto& model) { return model.state().position; }, model_);
}

Eigen::Vector3d SimulatedRobot::velocity() const {
  if (const auto* multirotor = std::get_if<MultirotorModel>(&model_)) {
    return multirotor->state().velocity;
  }
  const Eigen::Vector2d& planar = std::get<GroundRobotModel>(model_).state().velocity;
  return {planar.x(), planar.y(), 0.0};
}

Eigen::Quaterniond SimulatedRobot::orientation() const {
  return std::visit([](const auto& model) { return model.orientation(); }, model_);
}

TrueState SimulatedRobot::true_state(fleet::TimeNs now) const {
  TrueState state;
  state.id = spec_.id;
  state.kind = spec_.kind;
  state.stamp = now;
  state.orientation = orientation();
  state.last_command = command_received_;
  if (const auto* multirotor = std::get_if<MultirotorModel>(&model_)) {
    const MultirotorState& body = multirotor->state();
    state.position = body.position;
    state.velocity = body.velocity;
    state.acceleration = body.acceleration;
    state.roll = body.roll;
    state.pitch = body.pitch;
    state.yaw = body.yaw;
    state.thrust = body.thrust;
    state.true_mass = multirotor->true_mass();
    state.landed = body.landed;
    return state;
  }
  const GroundRobotState& body = std::get<GroundRobotModel>(model_).state();
  state.position = body.position;
  state.velocity << body.velocity, 0.0;
  state.acceleration << body.acceleration, 0.0;
  state.yaw = body.yaw;
  return state;
}

}  // namespace lf::sim
