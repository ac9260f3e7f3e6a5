#include "fleet_api/wire_conversions.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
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

std::string member(std::string_view parent, std::string_view name) {
  return std::string(parent) + "." + std::string(name);
}

// Checks value, spelling out "parent.name" only when it is not finite.
double finite(double value, std::string_view parent, std::string_view name) {
  if (!std::isfinite(value)) require_finite(value, member(parent, name));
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

fleet::RobotKind from_wire_kind(lf_dds_RobotKind kind, std::string_view field) {
  require_enum_value(static_cast<long long>(kind), lf_dds_GROUND, field);
  return static_cast<fleet::RobotKind>(kind);
}

lf_dds_AgentStatus to_wire_status(fleet::AgentStatus status, std::string_view field) {
  require_enum_value(static_cast<long long>(status), lf_dds_FAILSAFE, field);
  return static_cast<lf_dds_AgentStatus>(status);
}

fleet::AgentStatus from_wire_status(lf_dds_AgentStatus status, std::string_view field) {
  require_enum_value(static_cast<long long>(status), lf_dds_FAILSAFE, field);
  return static_cast<fleet::AgentStatus>(status);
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

}  // namespace lf::dds
