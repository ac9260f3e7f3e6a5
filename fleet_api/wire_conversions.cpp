#include "fleet_api/wire_conversions.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace lf::dds {
namespace {

static_assert(lf_dds_MULTIROTOR == static_cast<int>(fleet::RobotKind::multirotor));
static_assert(lf_dds_GROUND == static_cast<int>(fleet::RobotKind::ground));
static_assert(lf_dds_IDLE == static_cast<int>(fleet::AgentStatus::idle));
static_assert(lf_dds_TRACKING == static_cast<int>(fleet::AgentStatus::tracking));
static_assert(lf_dds_HOLDING == static_cast<int>(fleet::AgentStatus::holding));
static_assert(lf_dds_FAILSAFE == static_cast<int>(fleet::AgentStatus::failsafe));
static_assert(lf_dds_SPHERE == static_cast<int>(fleet::ObstacleShape::sphere));
static_assert(lf_dds_CYLINDER == static_cast<int>(fleet::ObstacleShape::cylinder));
static_assert(lf_dds_BOX == static_cast<int>(fleet::ObstacleShape::box));

std::string member(std::string_view parent, std::string_view name) {
  return std::string(parent) + "." + std::string(name);
}

// Checks value, spelling out "parent.name" only when it is not finite.
double finite(double value, std::string_view parent, std::string_view name) {
  if (!std::isfinite(value)) require_finite(value, member(parent, name));
  return value;
}

// A position uncertainty: finite and not negative.
double uncertainty(double value) {
  finite(value, "RobotState", "position_uncertainty");
  if (value < 0) throw InvalidMessage("RobotState.position_uncertainty", "negative");
  return value;
}

lf_dds_Vector3 to_wire_vector(const Eigen::Vector3d& v, std::string_view field) {
  return {finite(v.x(), field, "x"), finite(v.y(), field, "y"), finite(v.z(), field, "z")};
}

Eigen::Vector3d from_wire_vector(const lf_dds_Vector3& v, std::string_view field) {
  return {finite(v.x, field, "x"), finite(v.y, field, "y"), finite(v.z, field, "z")};
}

lf_dds_Vector2 to_wire_vector(const Eigen::Vector2d& v, std::string_view field) {
  return {finite(v.x(), field, "x"), finite(v.y(), field, "y")};
}

Eigen::Vector2d from_wire_vector(const lf_dds_Vector2& v, std::string_view field) {
  return {finite(v.x, field, "x"), finite(v.y, field, "y")};
}

lf_dds_Quaternion to_wire_quaternion(const Eigen::Quaterniond& q, std::string_view field) {
  return {finite(q.w(), field, "w"), finite(q.x(), field, "x"), finite(q.y(), field, "y"),
          finite(q.z(), field, "z")};
}

Eigen::Quaterniond from_wire_quaternion(const lf_dds_Quaternion& q, std::string_view field) {
  return {finite(q.w, field, "w"), finite(q.x, field, "x"), finite(q.y, field, "y"),
          finite(q.z, field, "z")};
}

lf_dds_RobotKind to_wire_kind(fleet::RobotKind kind, std::string_view field) {
  require_enum_value(static_cast<long long>(kind), lf_dds_GROUND, field);
  return static_cast<lf_dds_RobotKind>(kind);
}

// A wire enum's value as its bytes hold it: another implementation may send any, and loading a
// value outside the enum's range as the enum is undefined behaviour (UBSan: "not a valid value").
template <class WireEnum>
long long raw_enum(const WireEnum& field) {
  std::underlying_type_t<WireEnum> value{};
  static_assert(sizeof value == sizeof field);
  std::memcpy(&value, &field, sizeof value);
  return static_cast<long long>(value);
}

fleet::RobotKind from_wire_kind(const lf_dds_RobotKind& kind, std::string_view field) {
  const long long value = raw_enum(kind);
  require_enum_value(value, lf_dds_GROUND, field);
  return static_cast<fleet::RobotKind>(value);
}

lf_dds_AgentStatus to_wire_status(fleet::AgentStatus status, std::string_view field) {
  require_enum_value(static_cast<long long>(status), lf_dds_FAILSAFE, field);
  return static_cast<lf_dds_AgentStatus>(status);
}

fleet::AgentStatus from_wire_status(const lf_dds_AgentStatus& status, std::string_view field) {
  const long long value = raw_enum(status);
  require_enum_value(value, lf_dds_FAILSAFE, field);
  return static_cast<fleet::AgentStatus>(value);
}

double positive_step(double dt, std::string_view field) {
  require_finite(dt, field);
  if (dt <= 0) throw InvalidMessage(field, "not positive (" + std::to_string(dt) + ")");
  return dt;
}

lf_dds_AttitudeCommand to_wire_attitude(const fleet::AttitudeCommand& a, std::string_view field) {
  return {finite(a.roll, field, "roll"), finite(a.pitch, field, "pitch"),
          finite(a.yaw_rate, field, "yaw_rate"), finite(a.thrust, field, "thrust")};
}

fleet::AttitudeCommand from_wire_attitude(const lf_dds_AttitudeCommand& a, std::string_view field) {
  return {finite(a.roll, field, "roll"), finite(a.pitch, field, "pitch"),
          finite(a.yaw_rate, field, "yaw_rate"), finite(a.thrust, field, "thrust")};
}

lf_dds_VelocityCommand to_wire_velocity(const fleet::VelocityCommand& v, std::string_view field) {
  return {to_wire_vector(v.velocity, member(field, "velocity")),
          finite(v.yaw_rate, field, "yaw_rate")};
}

fleet::VelocityCommand from_wire_velocity(const lf_dds_VelocityCommand& v, std::string_view field) {
  return {from_wire_vector(v.velocity, member(field, "velocity")),
          finite(v.yaw_rate, field, "yaw_rate")};
}

lf_dds_ObstacleShape to_wire_shape(fleet::ObstacleShape shape, std::string_view field) {
  require_enum_value(static_cast<long long>(shape), lf_dds_BOX, field);
  return static_cast<lf_dds_ObstacleShape>(shape);
}

fleet::ObstacleShape from_wire_shape(const lf_dds_ObstacleShape& shape, std::string_view field) {
  const long long value = raw_enum(shape);
  require_enum_value(value, lf_dds_BOX, field);
  return static_cast<fleet::ObstacleShape>(value);
}

// The shortest text that reads back as `value` (1e+300, -0.3), for messages.
std::string number_text(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

// A radius or half extent: finite, not negative and at most lf_dds_OBSTACLE_MAX_EXTENT, so that
// a reader's geometry (squares, sums) cannot overflow on it.
double extent(double value, std::string_view parent, std::string_view name) {
  if (std::isfinite(value) && value >= 0 && value <= lf_dds_OBSTACLE_MAX_EXTENT) return value;
  const std::string field = member(parent, name);
  require_finite(value, field);
  if (value < 0) throw InvalidMessage(field, "negative (" + number_text(value) + ")");
  throw InvalidMessage(field, "more than the " + number_text(lf_dds_OBSTACLE_MAX_EXTENT) +
                                  " m allowed (" + number_text(value) + ")");
}

Eigen::Vector3d extents(const Eigen::Vector3d& v, std::string_view field) {
  return {extent(v.x(), field, "x"), extent(v.y(), field, "y"), extent(v.z(), field, "z")};
}

// A cylinder's height range, checked once both ends are known to be finite.
void require_ordered_heights(double z_min, double z_max, std::string_view parent) {
  if (z_max >= z_min) return;
  throw InvalidMessage(member(parent, "z_max"),
                       "less than z_min (" + number_text(z_max) + " < " + number_text(z_min) + ")");
}

lf_dds_ObstacleState to_wire_obstacle(const fleet::ObstacleState& obstacle,
                                      std::string_view field) {
  lf_dds_ObstacleState wire{};
  copy_bounded_string(obstacle.id, wire.id, member(field, "id"));
  wire.shape = to_wire_shape(obstacle.shape, member(field, "shape"));
  wire.stamp = obstacle.stamp;
  wire.center = to_wire_vector(obstacle.center, member(field, "center"));
  wire.velocity = to_wire_vector(obstacle.velocity, member(field, "velocity"));
  wire.radius = extent(obstacle.radius, field, "radius");
  wire.z_min = finite(obstacle.z_min, field, "z_min");
  wire.z_max = finite(obstacle.z_max, field, "z_max");
  require_ordered_heights(wire.z_min, wire.z_max, field);
  const Eigen::Vector3d half = extents(obstacle.half_extents, member(field, "half_extents"));
  wire.half_extents = {half.x(), half.y(), half.z()};
  return wire;
}

fleet::ObstacleState from_wire_obstacle(const lf_dds_ObstacleState& wire, std::string_view field) {
  fleet::ObstacleState obstacle;
  obstacle.id = read_bounded_string(wire.id, member(field, "id"));
  obstacle.shape = from_wire_shape(wire.shape, member(field, "shape"));
  obstacle.stamp = wire.stamp;
  obstacle.center = from_wire_vector(wire.center, member(field, "center"));
  obstacle.velocity = from_wire_vector(wire.velocity, member(field, "velocity"));
  obstacle.radius = extent(wire.radius, field, "radius");
  obstacle.z_min = finite(wire.z_min, field, "z_min");
  obstacle.z_max = finite(wire.z_max, field, "z_max");
  require_ordered_heights(obstacle.z_min, obstacle.z_max, field);
  obstacle.half_extents = extents({wire.half_extents.x, wire.half_extents.y, wire.half_extents.z},
                                  member(field, "half_extents"));
  return obstacle;
}

}  // namespace

WirePlan to_wire(const fleet::PlanMessage& plan) {
  lf_dds_Plan header{};
  copy_bounded_string(plan.robot, header.robot, "PlanMessage.robot");
  header.plan_id = plan.plan_id;
  header.t0 = plan.t0;
  header.dt = positive_step(plan.dt, "PlanMessage.dt");
  require_at_most(plan.waypoints.size(), lf_dds_PLAN_MAX_WAYPOINTS, "PlanMessage.waypoints");
  std::vector<lf_dds_Vector3> waypoints;
  waypoints.reserve(plan.waypoints.size());
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    waypoints.push_back(to_wire_vector(plan.waypoints[k], element("PlanMessage.waypoints", k)));
  }
  header.start_velocity = to_wire_vector(plan.start_velocity, "PlanMessage.start_velocity");
  return WirePlan(header, std::move(waypoints));
}

fleet::PlanMessage from_wire(const lf_dds_Plan& plan) {
  fleet::PlanMessage message;
  message.robot = read_bounded_string(plan.robot, "PlanMessage.robot");
  message.plan_id = plan.plan_id;
  message.t0 = plan.t0;
  message.dt = positive_step(plan.dt, "PlanMessage.dt");
  require_at_most(plan.waypoints._length, lf_dds_PLAN_MAX_WAYPOINTS, "PlanMessage.waypoints");
  message.waypoints.reserve(plan.waypoints._length);
  for (std::uint32_t k = 0; k < plan.waypoints._length; ++k) {
    message.waypoints.push_back(
        from_wire_vector(plan.waypoints._buffer[k], element("PlanMessage.waypoints", k)));
  }
  message.start_velocity = from_wire_vector(plan.start_velocity, "PlanMessage.start_velocity");
  return message;
}

lf_dds_RobotState to_wire(const fleet::RobotState& state) {
  lf_dds_RobotState wire{};
  copy_bounded_string(state.robot, wire.robot, "RobotState.robot");
  wire.stamp = state.stamp;
  wire.kind = to_wire_kind(state.kind, "RobotState.kind");
  wire.position = to_wire_vector(state.position, "RobotState.position");
  wire.velocity = to_wire_vector(state.velocity, "RobotState.velocity");
  wire.acceleration = to_wire_vector(state.acceleration, "RobotState.acceleration");
  wire.yaw = finite(state.yaw, "RobotState", "yaw");
  wire.status = to_wire_status(state.status, "RobotState.status");
  wire.tracking_error = finite(state.tracking_error, "RobotState", "tracking_error");
  wire.plan_id = state.plan_id;
  wire.position_uncertainty = uncertainty(state.position_uncertainty);
  return wire;
}

fleet::RobotState from_wire(const lf_dds_RobotState& state) {
  fleet::RobotState message;
  message.robot = read_bounded_string(state.robot, "RobotState.robot");
  message.stamp = state.stamp;
  message.kind = from_wire_kind(state.kind, "RobotState.kind");
  message.position = from_wire_vector(state.position, "RobotState.position");
  message.velocity = from_wire_vector(state.velocity, "RobotState.velocity");
  message.acceleration = from_wire_vector(state.acceleration, "RobotState.acceleration");
  message.yaw = finite(state.yaw, "RobotState", "yaw");
  message.status = from_wire_status(state.status, "RobotState.status");
  message.tracking_error = finite(state.tracking_error, "RobotState", "tracking_error");
  message.plan_id = state.plan_id;
  message.position_uncertainty = uncertainty(state.position_uncertainty);
  return message;
}

lf_dds_Pose to_wire(const fleet::Pose& pose) {
  lf_dds_Pose wire{};
  copy_bounded_string(pose.robot, wire.robot, "Pose.robot");
  wire.stamp = pose.stamp;
  wire.position = to_wire_vector(pose.position, "Pose.position");
  wire.orientation = to_wire_quaternion(pose.orientation, "Pose.orientation");
  return wire;
}

fleet::Pose from_wire(const lf_dds_Pose& pose) {
  fleet::Pose message;
  message.robot = read_bounded_string(pose.robot, "Pose.robot");
  message.stamp = pose.stamp;
  message.position = from_wire_vector(pose.position, "Pose.position");
  message.orientation = from_wire_quaternion(pose.orientation, "Pose.orientation");
  return message;
}

lf_dds_Command to_wire(const fleet::Command& command) {
  lf_dds_Command wire{};
  copy_bounded_string(command.robot, wire.robot, "Command.robot");
  wire.stamp = command.stamp;
  wire.kind = to_wire_kind(command.kind, "Command.kind");
  wire.attitude = to_wire_attitude(command.attitude, "Command.attitude");
  wire.velocity = to_wire_velocity(command.velocity, "Command.velocity");
  return wire;
}

fleet::Command from_wire(const lf_dds_Command& command) {
  fleet::Command message;
  message.robot = read_bounded_string(command.robot, "Command.robot");
  message.stamp = command.stamp;
  message.kind = from_wire_kind(command.kind, "Command.kind");
  message.attitude = from_wire_attitude(command.attitude, "Command.attitude");
  message.velocity = from_wire_velocity(command.velocity, "Command.velocity");
  return message;
}

WireHeartbeat to_wire(const fleet::ServerHeartbeat& heartbeat) {
  lf_dds_ServerHeartbeat header{};
  copy_bounded_string(heartbeat.server, header.server, "ServerHeartbeat.server");
  header.stamp = heartbeat.stamp;
  header.sequence = heartbeat.sequence;
  require_at_most(heartbeat.obstacles.size(), lf_dds_HEARTBEAT_MAX_OBSTACLES,
                  "ServerHeartbeat.obstacles");
  std::vector<lf_dds_ObstacleState> obstacles;
  obstacles.reserve(heartbeat.obstacles.size());
  for (std::size_t k = 0; k < heartbeat.obstacles.size(); ++k) {
    obstacles.push_back(
        to_wire_obstacle(heartbeat.obstacles[k], element("ServerHeartbeat.obstacles", k)));
  }
  return WireHeartbeat(header, std::move(obstacles));
}

fleet::ServerHeartbeat from_wire(const lf_dds_ServerHeartbeat& heartbeat) {
  fleet::ServerHeartbeat message;
  message.server = read_bounded_string(heartbeat.server, "ServerHeartbeat.server");
  message.stamp = heartbeat.stamp;
  message.sequence = heartbeat.sequence;
  require_at_most(heartbeat.obstacles._length, lf_dds_HEARTBEAT_MAX_OBSTACLES,
                  "ServerHeartbeat.obstacles");
  message.obstacles.reserve(heartbeat.obstacles._length);
  for (std::uint32_t k = 0; k < heartbeat.obstacles._length; ++k) {
    message.obstacles.push_back(from_wire_obstacle(heartbeat.obstacles._buffer[k],
                                                   element("ServerHeartbeat.obstacles", k)));
  }
  return message;
}

}  // namespace lf::dds
