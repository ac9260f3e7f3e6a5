// Fleet topics between real Cyclone DDS participants on loopback: plans, states, poses, commands
// and heartbeats arrive; plans are transient-local and kept per robot; invalid data never gets
// through. Every test runs on its own domain id (160..169) so that `ctest -j` runs cannot
// cross-talk.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fleet_api/fleet_dds.hpp"

namespace lf::test {
namespace {

using namespace std::chrono_literals;

constexpr auto kTimeout = 10s;        // discovery and delivery on loopback take milliseconds
constexpr auto kQuietPeriod = 300ms;  // how long "nothing arrives" is watched

dds::DomainConfig domain(dds_domainid_t id) {
  return {.domain_id = id};
}

fleet::PlanMessage plan_for(const std::string& robot, std::uint64_t plan_id) {
  fleet::PlanMessage plan;
  plan.robot = robot;
  plan.plan_id = plan_id;
  plan.t0 = 1'700'000'000'000'000'000;
  plan.dt = 0.2;
  plan.waypoints = {{0, 0, 1}, {0.2, 0.1, 1}, {0.4, 0.2, 1.1}};
  return plan;
}

// The plans that arrive within kTimeout, after the first batch is there.
std::vector<fleet::PlanMessage> receive(dds::PlanReader& reader) {
  if (!reader.wait_for_data(kTimeout)) return {};
  return reader.take();
}

void expect_plan(const fleet::PlanMessage& got, const fleet::PlanMessage& sent) {
  EXPECT_EQ(got.robot, sent.robot);
  EXPECT_EQ(got.plan_id, sent.plan_id);
  EXPECT_EQ(got.t0, sent.t0);
  EXPECT_EQ(got.dt, sent.dt);
  EXPECT_EQ(got.waypoints, sent.waypoints);
}

TEST(DdsPubSub, PlanWrittenByOneParticipantReachesAnother) {
  dds::Participant server(domain(160));
  dds::Participant agent(server.domain());
  dds::PlanReader reader(agent);
  dds::PlanWriter writer(server);
  ASSERT_TRUE(writer.wait_for_readers(1, kTimeout));

  const fleet::PlanMessage sent = plan_for("cf01", 1);
  writer.write(sent);
  const auto plans = receive(reader);
  ASSERT_EQ(plans.size(), 1u);
  expect_plan(plans[0], sent);
}

TEST(DdsPubSub, LateReaderStillGetsTheCurrentPlan) {
  dds::Participant server(domain(161));
  dds::PlanWriter writer(server);
  const fleet::PlanMessage sent = plan_for("cf01", 7);
  writer.write(sent);

  dds::Participant late_agent(server.domain());
  dds::PlanReader reader(late_agent);
  const auto plans = receive(reader);
  ASSERT_EQ(plans.size(), 1u);
  expect_plan(plans[0], sent);
}

TEST(DdsPubSub, KeepsTheLastPlanOfEachRobot) {
  dds::Participant server(domain(162));
  dds::PlanWriter writer(server);
  writer.write(plan_for("cf01", 1));
  writer.write(plan_for("cf01", 2));
  writer.write(plan_for("cf02", 3));

  dds::Participant late_agent(server.domain());
  dds::PlanReader reader(late_agent);
  ASSERT_TRUE(reader.wait_for_writers(1, kTimeout));
  std::vector<fleet::PlanMessage> plans;
  while (plans.size() < 2 && reader.wait_for_data(kTimeout)) {
    for (auto& plan : reader.take()) plans.push_back(std::move(plan));
  }
  ASSERT_EQ(plans.size(), 2u);
  if (plans[0].robot != "cf01") std::swap(plans[0], plans[1]);
  expect_plan(plans[0], plan_for("cf01", 2));
  expect_plan(plans[1], plan_for("cf02", 3));
  EXPECT_FALSE(reader.wait_for_data(kQuietPeriod));
}

TEST(DdsPubSub, RobotStatePoseAndCommandArrive) {
  dds::Participant agent(domain(163));
  dds::Participant server(agent.domain());
  dds::RobotStateWriter state_writer(agent);
  dds::PoseWriter pose_writer(agent);
  dds::CommandWriter command_writer(agent);
  dds::RobotStateReader state_reader(server);
  dds::PoseReader pose_reader(server);
  dds::CommandReader command_reader(server);
  ASSERT_TRUE(state_writer.wait_for_readers(1, kTimeout));
  ASSERT_TRUE(pose_writer.wait_for_readers(1, kTimeout));
  ASSERT_TRUE(command_writer.wait_for_readers(1, kTimeout));

  fleet::RobotState state;
  state.robot = "rm1";
  state.kind = fleet::RobotKind::ground;
  state.status = fleet::AgentStatus::tracking;
  state.position = {1, 2, 0};
  state.plan_id = 5;
  state_writer.write(state);
  fleet::Pose pose;
  pose.robot = "rm1";
  pose.stamp = 123;
  pose.position = {1, 2, 0};
  pose_writer.write(pose);
  fleet::Command command;
  command.robot = "rm1";
  command.kind = fleet::RobotKind::ground;
  command.velocity = {{0.3, -0.1}, 0.2};
  command_writer.write(command);

  ASSERT_TRUE(state_reader.wait_for_data(kTimeout));
  const auto states = state_reader.take();
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].status, fleet::AgentStatus::tracking);
  EXPECT_EQ(states[0].position, state.position);
  EXPECT_EQ(states[0].plan_id, 5u);

  ASSERT_TRUE(pose_reader.wait_for_data(kTimeout));
  const auto poses = pose_reader.take();
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].stamp, 123);
  EXPECT_EQ(poses[0].position, pose.position);

  ASSERT_TRUE(command_reader.wait_for_data(kTimeout));
  const auto commands = command_reader.take();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].kind, fleet::RobotKind::ground);
  EXPECT_EQ(commands[0].velocity.velocity, command.velocity.velocity);
}

TEST(DdsPubSub, InvalidPlanIsRejectedAndNotSent) {
  dds::Participant server(domain(164));
  dds::Participant agent(server.domain());
  dds::PlanReader reader(agent);
  dds::PlanWriter writer(server);
  ASSERT_TRUE(writer.wait_for_readers(1, kTimeout));

  fleet::PlanMessage invalid = plan_for("cf01", 1);
  invalid.waypoints[2].z() = std::nan("");
  try {
    writer.write(invalid);
    FAIL() << "an invalid plan was written";
  } catch (const dds::InvalidMessage& rejected) {
    EXPECT_EQ(std::string(rejected.what()).rfind("PlanMessage.waypoints[2].z: ", 0), 0u)
        << rejected.what();
  }
  EXPECT_FALSE(reader.wait_for_data(kQuietPeriod));
}

TEST(DdsPubSub, ReaderDropsInvalidSamplesOfForeignWriters) {
  using Traits = dds::TopicTraits<fleet::PlanMessage>;
  dds::Participant foreign(domain(165));
  dds::Participant agent(foreign.domain());
  dds::PlanReader reader(agent);
  // A writer of the raw IDL type, as another implementation would be: nothing validates for it.
  const dds::Entity topic =
      dds::create_topic(foreign, Traits::descriptor(), Traits::name, Traits::qos());
  const dds::Entity raw_writer = dds::create_writer(foreign, topic, Traits::qos());
  ASSERT_TRUE(dds::wait_for_readers(raw_writer.get(), 1, kTimeout));

  const dds::WirePlan good = dds::to_wire(plan_for("good", 1));
  lf_dds_Plan bad = dds::to_wire(plan_for("bad", 2)).sample();
  bad.waypoints._length = 0;
  bad.dt = std::nan("");
  ASSERT_EQ(dds_write(raw_writer.get(), &bad), DDS_RETCODE_OK);
  ASSERT_EQ(dds_write(raw_writer.get(), &good.sample()), DDS_RETCODE_OK);

  std::vector<fleet::PlanMessage> plans;
  std::vector<std::string> rejections;
  while (plans.size() + rejections.size() < 2 && reader.wait_for_data(kTimeout)) {
    for (auto& plan : reader.take()) plans.push_back(std::move(plan));
    for (auto& why : reader.take_rejections()) rejections.push_back(std::move(why));
  }
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].robot, "good");
  ASSERT_EQ(rejections.size(), 1u);
  EXPECT_EQ(rejections[0].rfind("PlanMessage.dt: ", 0), 0u) << rejections[0];
}

TEST(DdsPubSub, HeartbeatArrivesAndAHostileOneIsDropped) {
  using Traits = dds::TopicTraits<fleet::ServerHeartbeat>;
  dds::Participant server(domain(169));
  dds::Participant foreign(server.domain());
  dds::Participant agent(server.domain());
  dds::HeartbeatReader reader(agent);
  dds::HeartbeatWriter writer(server);
  const dds::Entity topic =
      dds::create_topic(foreign, Traits::descriptor(), Traits::name, Traits::qos());
  const dds::Entity raw_writer = dds::create_writer(foreign, topic, Traits::qos());
  ASSERT_TRUE(writer.wait_for_readers(1, kTimeout));
  ASSERT_TRUE(dds::wait_for_readers(raw_writer.get(), 1, kTimeout));

  fleet::ServerHeartbeat heartbeat;
  heartbeat.server = "lf-server";
  heartbeat.stamp = 1'700'000'000'000'000'000;
  heartbeat.sequence = 1;
  fleet::ObstacleState person;
  person.id = "person1";
  person.shape = fleet::ObstacleShape::cylinder;
  person.center = {0.5, 3, 1};
  person.velocity = {0.8, 0, 0};
  person.radius = 0.25;
  person.z_max = 2;
  heartbeat.obstacles = {person};
  writer.write(heartbeat);
  fleet::ServerHeartbeat rogue = heartbeat;
  rogue.server = "rogue";
  const dds::WireHeartbeat wire = dds::to_wire(rogue);
  lf_dds_ServerHeartbeat hostile = wire.sample();
  lf_dds_ObstacleState bad = wire.sample().obstacles._buffer[0];
  bad.radius = -std::nan("");  // another implementation's: nothing validated it
  hostile.obstacles._buffer = &bad;
  ASSERT_EQ(dds_write(raw_writer.get(), &hostile), DDS_RETCODE_OK);

  std::vector<fleet::ServerHeartbeat> heartbeats;
  std::vector<std::string> rejections;
  while (heartbeats.size() + rejections.size() < 2 && reader.wait_for_data(kTimeout)) {
    for (auto& beat : reader.take()) heartbeats.push_back(std::move(beat));
    for (auto& why : reader.take_rejections()) rejections.push_back(std::move(why));
  }
  ASSERT_EQ(heartbeats.size(), 1u);
  EXPECT_EQ(heartbeats[0].server, "lf-server");
  ASSERT_EQ(heartbeats[0].obstacles.size(), 1u);
  EXPECT_EQ(heartbeats[0].obstacles[0].id, "person1");
  EXPECT_EQ(heartbeats[0].obstacles[0].velocity, person.velocity);
  ASSERT_EQ(rejections.size(), 1u);
  EXPECT_EQ(rejections[0].rfind("ServerHeartbeat.obstacles[0].radius: not finite", 0), 0u)
      << rejections[0];
}

TEST(DdsPubSub, DifferentDomainIdsDoNotSeeEachOther) {
  dds::Participant server(domain(166));
  dds::Participant elsewhere(domain(167));
  dds::PlanWriter writer(server);
  dds::PlanReader reader(elsewhere);
  writer.write(plan_for("cf01", 1));
  EXPECT_FALSE(reader.wait_for_writers(1, kQuietPeriod));
  EXPECT_FALSE(reader.wait_for_data(kQuietPeriod));
}

TEST(DdsPubSub, ADomainIdIsCreatedOncePerProcess) {
  const dds::Participant first(domain(168));
  EXPECT_THROW(dds::Participant{domain(168)}, std::runtime_error);
  EXPECT_NO_THROW(dds::Participant{first.domain()});
}

TEST(DdsPubSub, RejectsDomainIdsOutOfRange) {
  try {
    dds::Participant participant(domain(dds::kMaxDomainId + 1));
    FAIL() << "an out-of-range domain id was accepted";
  } catch (const std::invalid_argument& rejected) {
    EXPECT_EQ(std::string(rejected.what()).rfind("DomainConfig.domain_id: ", 0), 0u)
        << rejected.what();
  }
}

}  // namespace
}  // namespace lf::test
