#include "sim_fleet/fleet_config.hpp"

#include <stdexcept>
#include <unordered_set>

namespace lf::sim {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument(std::string("fleet config: ").append(what));
}

void validate_robot(const FleetConfig& config, const RobotSpec& robot) {
  const std::string where = std::string("robot '").append(robot.id).append("': ");
  if (!(robot.radius > 0.0)) fail(where + "radius must be positive");
  if (!robot.start.allFinite()) fail(where + "start must be finite");
  if (robot.kind != fleet::RobotKind::multirotor) return;
  if (!(robot.nominal_mass > 0.0)) fail(where + "nominal_mass must be positive");
  if (!(1.0 + robot.mass_mismatch.value_or(config.mass_mismatch) > 0.0)) {
    fail(where + "mass_mismatch leaves no positive true mass");
  }
}

}  // namespace

FleetConfig fleet_config_for(const scenario::Scenario& instance) {
  FleetConfig config;
  config.environment = instance;
  const fleet::RobotKind kind =
      instance.workspace.planar() ? fleet::RobotKind::ground : fleet::RobotKind::multirotor;
  for (const scenario::Scenario::Agent& agent : instance.agents) {
    RobotSpec robot;
    robot.id = agent.id;
    robot.kind = agent.kind.value_or(kind);
    robot.radius = agent.radius.value_or(instance.agent_radius);
    robot.height = agent.height.value_or(0);
    robot.start = agent.start;
    config.robots.push_back(robot);
  }
  return config;
}

void validate(const FleetConfig& config) {
  std::unordered_set<std::string> ids;
  for (const RobotSpec& robot : config.robots) {
    if (robot.id.empty()) fail("a robot has an empty id");
    if (!ids.insert(robot.id).second)
      fail(std::string("robot id '").append(robot.id).append("' repeats"));
    validate_robot(config, robot);
  }
  if (config.physics_step <= 0) fail("physics_step must be positive");
  if (config.record_period <= 0 || config.record_period % config.physics_step != 0) {
    fail("record_period must be a positive multiple of physics_step");
  }
  if (config.ground_command_timeout < 0) fail("ground_command_timeout must not be negative");
  if (!(config.multirotor.attitude_time_constant > 0.0) ||
      !(config.ground.velocity_time_constant > 0.0) || !(config.ground.yaw_time_constant > 0.0)) {
    fail("time constants must be positive");
  }
  if (!(config.wind.correlation_time > 0.0)) fail("wind correlation_time must be positive");
}

}  // namespace lf::sim
