// The fleet messages and their IDL C forms: every type survives the round trip, and invalid data
// is rejected in either direction with an InvalidMessage that names the field (the heartbeat's
// obstacles included: NaN, negative or huge sizes, heights upside down, unknown shapes, too many).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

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

fleet::ServerHeartbeat sample_heartbeat() {
  fleet::ServerHeartbeat heartbeat;
  heartbeat.server = "lf-server";
  heartbeat.stamp = kStamp;
  heartbeat.sequence = 12;
  fleet::ObstacleState person;
  person.id = "person1";
  person.shape = fleet::ObstacleShape::cylinder;
  person.stamp = kStamp - 40'000'000;
  person.center = {0.5, 3.0, 1.0};
  person.velocity = {0.8, -0.1, 0};
  person.radius = 0.25;
  person.z_min = 0;
  person.z_max = 2;
  fleet::ObstacleState balloon;
  balloon.id = "balloon";
  balloon.shape = fleet::ObstacleShape::sphere;
  balloon.stamp = kStamp - 1'000'000'000;
  balloon.center = {3, 3, 1.5};
  balloon.radius = 0.3;
  fleet::ObstacleState crate;
  crate.id = std::string(lf_dds_OBSTACLE_ID_MAX_LENGTH, 'c');
  crate.shape = fleet::ObstacleShape::box;
  crate.stamp = kStamp - 9'000'000'000;
  crate.center = {4.1, 1, 1};
  crate.half_extents = {0.1, 1, 1};
  heartbeat.obstacles = {person, balloon, crate};
  return heartbeat;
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

void expect_obstacle(const fleet::ObstacleState& got, const fleet::ObstacleState& sent) {
  EXPECT_EQ(got.id, sent.id);
  EXPECT_EQ(got.shape, sent.shape);
  EXPECT_EQ(got.stamp, sent.stamp);
  EXPECT_EQ(got.center, sent.center);
  EXPECT_EQ(got.velocity, sent.velocity);
  EXPECT_EQ(got.radius, sent.radius);
  EXPECT_EQ(got.z_min, sent.z_min);
  EXPECT_EQ(got.z_max, sent.z_max);
  EXPECT_EQ(got.half_extents, sent.half_extents);
}

TEST(DdsConversion, HeartbeatRoundTrip) {
  const fleet::ServerHeartbeat heartbeat = sample_heartbeat();
  const dds::WireHeartbeat wire = to_wire(heartbeat);
  EXPECT_STREQ(wire.sample().server, "lf-server");
  ASSERT_EQ(wire.sample().obstacles._length, 3u);
  EXPECT_EQ(wire.sample().obstacles._buffer[0].shape, lf_dds_CYLINDER);
  const fleet::ServerHeartbeat back = from_wire(wire.sample());
  EXPECT_EQ(back.server, heartbeat.server);
  EXPECT_EQ(back.stamp, heartbeat.stamp);
  EXPECT_EQ(back.sequence, heartbeat.sequence);
  ASSERT_EQ(back.obstacles.size(), heartbeat.obstacles.size());
  for (std::size_t i = 0; i < back.obstacles.size(); ++i)
    expect_obstacle(back.obstacles[i], heartbeat.obstacles[i]);
}

TEST(DdsConversion, HeartbeatWithoutObstaclesAndWithTheMostRoundTrips) {
  fleet::ServerHeartbeat heartbeat = sample_heartbeat();
  heartbeat.obstacles.clear();
  EXPECT_TRUE(from_wire(to_wire(heartbeat).sample()).obstacles.empty());
  heartbeat.obstacles.assign(lf_dds_HEARTBEAT_MAX_OBSTACLES, sample_heartbeat().obstacles[0]);
  dds::WireHeartbeat first = to_wire(heartbeat);
  const dds::WireHeartbeat moved = std::move(first);
  EXPECT_EQ(from_wire(moved.sample()).obstacles.size(), lf_dds_HEARTBEAT_MAX_OBSTACLES);
}

TEST(DdsConversion, RejectsInvalidHeartbeats) {
  fleet::ServerHeartbeat heartbeat = sample_heartbeat();
  heartbeat.obstacles[2].center.y() = kNaN;
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }),
                        "ServerHeartbeat.obstacles[2].center.y");

  heartbeat = sample_heartbeat();
  heartbeat.obstacles[1].radius = -0.3;
  const std::string negative = rejection([&] { to_wire(heartbeat); });
  EXPECT_EQ(negative, "ServerHeartbeat.obstacles[1].radius: negative (-0.3)");

  heartbeat = sample_heartbeat();
  heartbeat.obstacles[2].half_extents.z() = 1e300;  // finite, but no arena is that large
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }),
                        "ServerHeartbeat.obstacles[2].half_extents.z");

  heartbeat = sample_heartbeat();
  heartbeat.obstacles[0].z_max = -1;
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }),
                        "ServerHeartbeat.obstacles[0].z_max");

  heartbeat = sample_heartbeat();
  heartbeat.obstacles[0].velocity.x() = kInfinity;
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }),
                        "ServerHeartbeat.obstacles[0].velocity.x");

  heartbeat = sample_heartbeat();
  heartbeat.obstacles[2].id.push_back('c');  // 65 characters
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }), "ServerHeartbeat.obstacles[2].id");

  heartbeat = sample_heartbeat();
  heartbeat.obstacles[1].shape = static_cast<fleet::ObstacleShape>(3);
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }),
                        "ServerHeartbeat.obstacles[1].shape");

  heartbeat = sample_heartbeat();
  heartbeat.server.clear();
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }), "ServerHeartbeat.server");

  heartbeat = sample_heartbeat();
  heartbeat.obstacles.assign(lf_dds_HEARTBEAT_MAX_OBSTACLES + 1, heartbeat.obstacles[0]);
  expect_rejected_field(rejection([&] { to_wire(heartbeat); }), "ServerHeartbeat.obstacles");
}

// What another implementation might send: each bad field is named, whatever the shape.
TEST(DdsConversion, RejectsInvalidIncomingHeartbeats) {
  const dds::WireHeartbeat wire = to_wire(sample_heartbeat());
  std::vector<lf_dds_ObstacleState> obstacles(wire.sample().obstacles._buffer,
                                              wire.sample().obstacles._buffer + 3);
  auto rejected_with = [&](const std::function<void(lf_dds_ObstacleState&)>& spoil) {
    std::vector<lf_dds_ObstacleState> spoilt = obstacles;
    spoil(spoilt[2]);
    lf_dds_ServerHeartbeat sample = wire.sample();
    sample.obstacles._buffer = spoilt.data();
    return rejection([&] { from_wire(sample); });
  };
  expect_rejected_field(
      rejected_with([](auto& o) { o.shape = static_cast<lf_dds_ObstacleShape>(7); }),
      "ServerHeartbeat.obstacles[2].shape");
  expect_rejected_field(
      rejected_with([](auto& o) { o.shape = static_cast<lf_dds_ObstacleShape>(-1); }),
      "ServerHeartbeat.obstacles[2].shape");
  expect_rejected_field(rejected_with([](auto& o) { o.radius = kNaN; }),
                        "ServerHeartbeat.obstacles[2].radius");
  expect_rejected_field(rejected_with([](auto& o) { o.radius = -1; }),
                        "ServerHeartbeat.obstacles[2].radius");
  expect_rejected_field(rejected_with([](auto& o) { o.half_extents.x = -0.1; }),
                        "ServerHeartbeat.obstacles[2].half_extents.x");
  expect_rejected_field(rejected_with([](auto& o) { o.z_min = kNaN; }),
                        "ServerHeartbeat.obstacles[2].z_min");
  expect_rejected_field(rejected_with([](auto& o) { o.z_min = 3; }),
                        "ServerHeartbeat.obstacles[2].z_max");
  expect_rejected_field(rejected_with([](auto& o) { std::memset(o.id, 'x', sizeof o.id); }),
                        "ServerHeartbeat.obstacles[2].id");
  expect_rejected_field(rejected_with([](auto& o) { o.id[0] = '\0'; }),
                        "ServerHeartbeat.obstacles[2].id");

  lf_dds_ServerHeartbeat too_many = wire.sample();
  too_many.obstacles._length = lf_dds_HEARTBEAT_MAX_OBSTACLES + 1;  // never read past the bound
  expect_rejected_field(rejection([&] { from_wire(too_many); }), "ServerHeartbeat.obstacles");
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
