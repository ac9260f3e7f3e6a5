// What a simulated fleet is made of: its robots, the environment, the scripted obstacles and the
// parameters of the dynamics, wind, motion capture and collision monitor, plus the one seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "scenario/scenario.hpp"
#include "sim_fleet/collision_monitor.hpp"
#include "sim_fleet/ground_robot_model.hpp"
#include "sim_fleet/motion_capture.hpp"
#include "sim_fleet/multirotor_model.hpp"
#include "sim_fleet/scripted_obstacle.hpp"
#include "sim_fleet/wind.hpp"

namespace lf::sim {

struct RobotSpec {
  std::string id;
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  double radius =
      0.1;  // m, the robot's bounding sphere (a ground robot's cylinder) for the monitor
  // m, the z of a ground robot's top, for the monitor's multirotor-over-ground check; 0: its
  // start's z plus its radius.
  double height = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  double start_yaw = 0;         // rad
  double nominal_mass = 0.034;  // kg, what the controllers assume (multirotors)
  // True mass = nominal (1 + mismatch); overrides FleetConfig::mass_mismatch when set.
  std::optional<double> mass_mismatch;
};

struct FleetConfig {
  std::vector<RobotSpec> robots;
  // Workspace and static obstacles (spheres, cylinders, boxes; an octomap is not monitored),
  // and the planner parameters written into recordings. Its agents give the recorded goals.
  scenario::Scenario environment;
  std::vector<ScriptedObstacleSpec> scripted_obstacles;

  MultirotorParams multirotor;
  GroundRobotParams ground;
  WindParams wind;  // multirotors only: ground robots are too heavy to notice it
  MotionCaptureParams motion_capture;
  CollisionThresholds collision;
  double mass_mismatch = 0.0;  // fraction, for every multirotor without its own

  fleet::TimeNs physics_step = 1'000'000;  // 1 ms
  fleet::TimeNs start_time = 0;            // fleet clock at the start (simulated, or unix epoch)
  // A ground robot stops after this long without a command, as the Robomaster chassis does; a
  // multirotor keeps its last command however old, its agent's failsafe is what handles that.
  fleet::TimeNs ground_command_timeout = 500'000'000;
  fleet::TimeNs record_period = 100'000'000;  // 10 Hz; a multiple of physics_step
  std::uint64_t seed = 0;
};

// One robot per agent of the instance at its start, with its own radius, kind and height (a
// mixed fleet's, docs/instance-format.md), else the instance's agent radius and the workspace's
// kind: ground robots when it is planar, else multirotors. The instance is the environment.
FleetConfig fleet_config_for(const scenario::Scenario& instance);

// Throws std::invalid_argument naming the first problem: empty or repeated ids, non-positive
// radius or mass, a true mass that is not positive, a bad step or record period.
void validate(const FleetConfig& config);

}  // namespace lf::sim
