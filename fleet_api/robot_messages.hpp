// In-process forms of the messages between the server, the control agents and the robots (or the
// simulated fleet). The DDS IDL in this folder mirrors them field for field; see README.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "base/fleet_time.hpp"
#include "fleet_api/agent_status.hpp"
#include "world/robot_body.hpp"

namespace lf::fleet {

// The messages' stamps are on the fleet's one time base, defined once in base/fleet_time.hpp;
// the wire contract names it too, since every stamp below is one. In lock-step simulation agents
// run off the newest pose stamp instead of their own clock.
using base::nanoseconds;
using base::seconds;
using base::TimeNs;

// The kinds of robot are world/'s (robot_body.hpp), shared with the planner and the simulator.
using world::RobotKind;

// World frame: ENU, z up, metres; gravity is -9.81 m/s^2 along z.
inline constexpr double kGravity = 9.81;

// Motion-capture pose of one robot (its measurement, noise and latency included).
struct Pose {
  std::string robot;
  TimeNs stamp = 0;  // when the measurement was taken
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// Multirotor inputs: roll and pitch of the ZYX Euler angles (yaw, pitch, roll), so that body z in
// the yaw-rotated frame is [cos(roll) sin(pitch), -sin(roll), cos(roll) cos(pitch)]; collective
// thrust in newtons along body z.
struct AttitudeCommand {
  double roll = 0;      // rad
  double pitch = 0;     // rad
  double yaw_rate = 0;  // rad/s
  double thrust = 0;    // N
};

// Holonomic ground robot inputs (e.g. Robomaster): world-frame planar velocity and yaw rate.
struct VelocityCommand {
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  double yaw_rate = 0;                                 // rad/s
};

struct Command {
  std::string robot;
  TimeNs stamp = 0;
  RobotKind kind = RobotKind::multirotor;
  AttitudeCommand attitude;  // when kind == multirotor
  VelocityCommand velocity;  // when kind == ground
};

// A robot's part of the team plan: waypoint k is due at t0 + k * dt, and the robot flies the
// quadratic B-spline of the waypoints (world/plan_reference.hpp), continuous in velocity. The
// curve begins half a step before t0, moving at start_velocity.
struct PlanMessage {
  std::string robot;
  std::uint64_t plan_id = 0;
  TimeNs t0 = 0;
  double dt = 0.2;  // seconds per step
  std::vector<Eigen::Vector3d> waypoints;
  Eigen::Vector3d start_velocity = Eigen::Vector3d::Zero();  // m/s, at t0 - dt / 2
};

// What a control agent reports about its robot (estimated, not ground truth).
struct RobotState {
  std::string robot;
  TimeNs stamp = 0;
  RobotKind kind = RobotKind::multirotor;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double yaw = 0;
  AgentStatus status = AgentStatus::idle;
  double tracking_error = 0;  // |reference position - estimated position|, metres
  std::uint64_t plan_id = 0;  // the plan being followed, 0 for none
  // m the true position may be from `position`: 0 while poses come in; a blind robot's dead
  // reckoning grows it, and the others keep this much farther from it.
  double position_uncertainty = 0;
};

enum class ObstacleShape : std::uint8_t { sphere = 0, cylinder = 1, box = 2 };

// An obstacle the server knows of, where it was at `stamp` and how fast it moves: a sphere
// (centre, radius), a vertical cylinder (centre x and y, radius, z_min to z_max; the server puts
// centre z midway between them and velocity z at 0) or an axis-aligned box (centre, half_extents).
// Only spheres and cylinders move. The fields a shape does not use are 0 and ignored.
struct ObstacleState {
  std::string id;
  ObstacleShape shape = ObstacleShape::sphere;
  TimeNs stamp = 0;  // when it was at `center` (its report)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  double radius = 0;                                       // sphere, cylinder
  double z_min = 0;                                        // cylinder
  double z_max = 0;                                        // cylinder
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box
};

// The server's heartbeat: it is alive while these keep coming (at least every 100 ms), and each
// carries every obstacle reported to it that is live now, so agents keep clear of them.
struct ServerHeartbeat {
  std::string server;          // which server (the key)
  TimeNs stamp = 0;            // when it was published
  std::uint64_t sequence = 0;  // counts up from 1 for each heartbeat of one server run
  std::vector<ObstacleState> obstacles;
};

}  // namespace lf::fleet
