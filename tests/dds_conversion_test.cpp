// The fleet messages and their IDL C forms: every type survives the round trip, and invalid data
// is rejected in either direction with an InvalidMessage that names the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "fleet_api/wire_conversions.hpp"

namespace lf::test {
namespace {

using dds::from_wire;
using dds::InvalidMessage;
using dds::to_wire;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr fleet::TimeNs kStamp = 1'700'000'000'123'456'789;

fleet::PlanMessage sample_plan() {
  fleet::PlanMessage plan;
  plan.robot = "cf07";
  plan.plan_id = 42;
  plan.t0 = kStamp;
  plan.dt = 0.25;
  plan.waypoints = {{0, 0, 1}, {0.5, -0.125, 1.25}, {1, 0.25, 1.5}};
  return plan;
}

fleet::RobotState sample_state() {
  fleet::RobotState state;
  state.robot = "rm2";
  state.stamp = kStamp;
  state.kind = fleet::RobotKind::ground;
  state.position = {1, 2, 0};
  state.velocity = {0.5, -0.5, 0};
  state.acceleration = {0.1, 0.2, 0};
  state.yaw = 1.5;
  state.status = fleet::AgentStatus::failsafe;
  state.tracking_error = 0.03;
  state.plan_id = 9;
  return state;
}

fleet::Pose sample_pose() {
  fleet::Pose pose;
  pose.robot = "cf01";
  pose.stamp = kStamp;
  pose.position = {-1, 0.5, 2};
  pose.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  return pose;
}

fleet::Command sample_command() {
  fleet::Command command;
  command.robot = "cf01";
  command.stamp = kStamp;
  command.kind = fleet::RobotKind::multirotor;
  command.attitude = {0.05, -0.1, 0.3, 0.33};
  command.velocity = {{0.4, -0.2}, 0.1};
  return command;
}

// The text of the InvalidMessage that `convert` throws, or "" (and a failure) when none.
template <class Conversion>
std::string rejection(Conversion convert) {
  try {
    convert();
  } catch (const InvalidMessage& rejected) {
    return rejected.what();
  }
  ADD_FAILURE() << "the conversion accepted invalid data";
  return "";
}

void expect_rejected_field(const std::string& what, const std::string& field) {
  EXPECT_EQ(what.rfind(field + ": ", 0), 0u) << what;
}

TEST(DdsConversion, PlanRoundTrip) {
  const fleet::PlanMessage plan = sample_plan();
  const dds::WirePlan wire = to_wire(plan);
  EXPECT_STREQ(wire.sample().robot, "cf07");
  ASSERT_EQ(wire.sample().waypoints._length, 3u);
  const fleet::PlanMessage back = from_wire(wire.sample());
  EXPECT_EQ(back.robot, plan.robot);
  EXPECT_EQ(back.plan_id, plan.plan_id);
  EXPECT_EQ(back.t0, plan.t0);
  EXPECT_EQ(back.dt, plan.dt);
  EXPECT_EQ(back.waypoints, plan.waypoints);
}

TEST(DdsConversion, EmptyPlanRoundTrip) {
  fleet::PlanMessage plan = sample_plan();
  plan.waypoints.clear();
  EXPECT_TRUE(from_wire(to_wire(plan).sample()).waypoints.empty());
}

TEST(DdsConversion, MovedWirePlanStillPointsAtItsWaypoints) {
  dds::WirePlan first = to_wire(sample_plan());
  const dds::WirePlan moved = std::move(first);
  EXPECT_EQ(from_wire(moved.sample()).waypoints, sample_plan().waypoints);
}

TEST(DdsConversion, RobotStateRoundTrip) {
  const fleet::RobotState state = sample_state();
  const fleet::RobotState back = from_wire(to_wire(state));
  EXPECT_EQ(back.robot, state.robot);
  EXPECT_EQ(back.stamp, state.stamp);
  EXPECT_EQ(back.kind, state.kind);
  EXPECT_EQ(back.position, state.position);
  EXPECT_EQ(back.velocity, state.velocity);
  EXPECT_EQ(back.acceleration, state.acceleration);
  EXPECT_EQ(back.yaw, state.yaw);
  EXPECT_EQ(back.status, state.status);
  EXPECT_EQ(back.tracking_error, state.tracking_error);
  EXPECT_EQ(back.plan_id, state.plan_id);
}

TEST(DdsConversion, PoseRoundTrip) {
  const fleet::Pose pose = sample_pose();
  const fleet::Pose back = from_wire(to_wire(pose));
  EXPECT_EQ(back.robot, pose.robot);
  EXPECT_EQ(back.stamp, pose.stamp);
  EXPECT_EQ(back.position, pose.position);
  EXPECT_EQ(back.orientation.coeffs(), pose.orientation.coeffs());
}

TEST(DdsConversion, CommandRoundTrip) {
  const fleet::Command command = sample_command();
  const fleet::Command back = from_wire(to_wire(command));
  EXPECT_EQ(back.robot, command.robot);
  EXPECT_EQ(back.stamp, command.stamp);
  EXPECT_EQ(back.kind, command.kind);
  EXPECT_EQ(back.attitude.roll, command.attitude.roll);
  EXPECT_EQ(back.attitude.pitch, command.attitude.pitch);
  EXPECT_EQ(back.attitude.yaw_rate, command.attitude.yaw_rate);
  EXPECT_EQ(back.attitude.thrust, command.attitude.thrust);
  EXPECT_EQ(back.velocity.velocity, command.velocity.velocity);
  EXPECT_EQ(back.velocity.yaw_rate, command.velocity.yaw_rate);
}

TEST(DdsConversion, RobotIdUpToTheBoundIsAccepted) {
  fleet::Pose pose = sample_pose();
  pose.robot = std::string(lf_dds_ROBOT_ID_MAX_LENGTH, 'r');
  EXPECT_EQ(from_wire(to_wire(pose)).robot, pose.robot);
}

TEST(DdsConversion, RejectsRobotIdOverTheBound) {
  fleet::PlanMessage plan = sample_plan();
  plan.robot = std::string(lf_dds_ROBOT_ID_MAX_LENGTH + 1, 'r');
  expect_rejected_field(rejection([&] { to_wire(plan); }), "PlanMessage.robot");
}

TEST(DdsConversion, RejectsEmptyRobotId) {
  fleet::Command command = sample_command();
  command.robot.clear();
  expect_rejected_field(rejection([&] { to_wire(command); }), "Command.robot");
}

TEST(DdsConversion, RejectsNonFiniteWaypoint) {
  fleet::PlanMessage plan = sample_plan();
  plan.waypoints[1].y() = kNaN;
  expect_rejected_field(rejection([&] { to_wire(plan); }), "PlanMessage.waypoints[1].y");
}

TEST(DdsConversion, RejectsOversizePlan) {
  fleet::PlanMessage plan = sample_plan();
  plan.waypoints.assign(lf_dds_PLAN_MAX_WAYPOINTS + 1, Eigen::Vector3d::Zero());
  expect_rejected_field(rejection([&] { to_wire(plan); }), "PlanMessage.waypoints");
}

TEST(DdsConversion, RejectsNonPositiveStep) {
  fleet::PlanMessage plan = sample_plan();
  plan.dt = 0;
  expect_rejected_field(rejection([&] { to_wire(plan); }), "PlanMessage.dt");
}

TEST(DdsConversion, RejectsNonFiniteNumbersInEveryMessage) {
  fleet::RobotState state = sample_state();
  state.acceleration.z() = kInfinity;
  expect_rejected_field(rejection([&] { to_wire(state); }), "RobotState.acceleration.z");

  fleet::Pose pose = sample_pose();
  pose.orientation.w() = kNaN;
  expect_rejected_field(rejection([&] { to_wire(pose); }), "Pose.orientation.w");

  fleet::Command command = sample_command();
  command.attitude.thrust = -kInfinity;
  expect_rejected_field(rejection([&] { to_wire(command); }), "Command.attitude.thrust");
  command = sample_command();
  command.velocity.velocity.x() = kNaN;
  expect_rejected_field(rejection([&] { to_wire(command); }), "Command.velocity.velocity.x");
}

TEST(DdsConversion, RejectsUnknownEnumValues) {
  fleet::RobotState state = sample_state();
  state.status = static_cast<fleet::AgentStatus>(7);
  expect_rejected_field(rejection([&] { to_wire(state); }), "RobotState.status");

  lf_dds_Command wire = to_wire(sample_command());
  wire.kind = static_cast<lf_dds_RobotKind>(5);
  expect_rejected_field(rejection([&] { from_wire(wire); }), "Command.kind");
}

TEST(DdsConversion, RejectsInvalidIncomingSamples) {
  lf_dds_Pose pose = to_wire(sample_pose());
  pose.position.y = kNaN;
  expect_rejected_field(rejection([&] { from_wire(pose); }), "Pose.position.y");

  lf_dds_Pose unterminated = to_wire(sample_pose());
  std::memset(unterminated.robot, 'x', sizeof unterminated.robot);
  expect_rejected_field(rejection([&] { from_wire(unterminated); }), "Pose.robot");

  const dds::WirePlan plan = to_wire(sample_plan());
  lf_dds_Plan stepless = plan.sample();
  stepless.dt = kNaN;
  expect_rejected_field(rejection([&] { from_wire(stepless); }), "PlanMessage.dt");
}

}  // namespace
}  // namespace lf::test
