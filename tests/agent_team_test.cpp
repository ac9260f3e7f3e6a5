// lf-agent's AgentTeam without DDS: lock-step stepping on pose stamps (commands answer poses,
// retransmissions, a loop slower than the poses) and robots that lost motion capture stepped on
// the team's clock into failsafe.
#include "control_agents/tools/agent_team.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <optional>

#include "control_agents/tools/agent_options.hpp"

namespace lf::control {
namespace {

constexpr fleet::TimeNs kMs = 1'000'000;

fleet::Pose pose_of(const std::string& robot, fleet::TimeNs stamp) {
  return {robot, stamp, Eigen::Vector3d(1, 1, 1), Eigen::Quaterniond::Identity()};
}

AgentTeam team_of(const std::vector<std::string>& ids, double rate_hz = 100) {
  AgentParameters multirotor = default_tool_parameters(fleet::RobotKind::multirotor);
  multirotor.loop_rate_hz = rate_hz;
  std::vector<TeamRobot> robots;
  for (const std::string& id : ids) robots.push_back({id, fleet::RobotKind::multirotor});
  return AgentTeam(robots, multirotor, default_tool_parameters(fleet::RobotKind::ground), {});
}

std::optional<fleet::Command> command_for(const TeamOutput& out, const std::string& robot) {
  for (const fleet::Command& command : out.commands) {
    if (command.robot == robot) return command;
  }
  return std::nullopt;
}

std::optional<fleet::RobotState> state_for(const TeamOutput& out, const std::string& robot) {
  for (const fleet::RobotState& state : out.states) {
    if (state.robot == robot) return state;
  }
  return std::nullopt;
}

TEST(AgentTeam, EachPoseIsAnsweredByACommandWithItsStamp) {
  AgentTeam team = team_of({"cf01", "cf02"});
  TeamOutput out;
  team.on_poses_lockstep({pose_of("cf01", 10 * kMs), pose_of("other", 10 * kMs)}, out);
  ASSERT_EQ(out.commands.size(), 1u);  // cf02 has had no pose: nothing to command yet
  EXPECT_EQ(out.commands[0].robot, "cf01");
  EXPECT_EQ(out.commands[0].stamp, 10 * kMs);
  EXPECT_TRUE(state_for(out, "cf02").has_value());  // but its state is reported
  EXPECT_EQ(team.clock(), std::optional<fleet::TimeNs>(10 * kMs));
}

TEST(AgentTeam, ARetransmittedPoseRepeatsTheCommandAndTheState) {
  AgentTeam team = team_of({"cf01"});
  TeamOutput first, again;
  team.on_poses_lockstep({pose_of("cf01", 10 * kMs)}, first);
  team.on_poses_lockstep({pose_of("cf01", 10 * kMs)}, again);
  ASSERT_EQ(again.commands.size(), 1u);
  EXPECT_EQ(again.commands[0].stamp, first.commands[0].stamp);
  EXPECT_EQ(again.commands[0].attitude.thrust, first.commands[0].attitude.thrust);
  EXPECT_EQ(again.states.size(), 1u);
}

TEST(AgentTeam, ASlowerLoopHoldsItsCommandBetweenSteps) {
  AgentTeam team = team_of({"cf01"}, 50);
  TeamOutput out;
  std::vector<fleet::Command> sent;
  for (int k = 0; k < 5; ++k) {
    out.clear();
    team.on_poses_lockstep({pose_of("cf01", k * 10 * kMs)}, out);
    ASSERT_EQ(out.commands.size(), 1u);
    EXPECT_EQ(out.commands[0].stamp, k * 10 * kMs);  // every pose is answered
    sent.push_back(out.commands[0]);
  }
  // Steps at 0, 20 and 40 ms; at 10 and 30 ms the command of the step before, restamped.
  EXPECT_EQ(sent[1].attitude.thrust, sent[0].attitude.thrust);
  EXPECT_EQ(sent[3].attitude.thrust, sent[2].attitude.thrust);
}

TEST(AgentTeam, ARobotWithoutPosesIsSteppedOnTheClockIntoFailsafe) {
  AgentTeam team = team_of({"cf01", "cf02"});
  TeamOutput out;
  std::optional<fleet::TimeNs> failsafe_at;
  std::optional<fleet::TimeNs> first_clock_step;
  for (fleet::TimeNs t = 0; t <= 1000 * kMs; t += 10 * kMs) {
    out.clear();
    std::vector<fleet::Pose> batch = {pose_of("cf01", t)};
    if (t <= 200 * kMs) batch.push_back(pose_of("cf02", t));  // cf02 lost after 200 ms
    team.on_poses_lockstep(batch, out);
    const std::optional<fleet::Command> command = command_for(out, "cf02");
    if (t > 200 * kMs && command && !first_clock_step) first_clock_step = command->stamp;
    const std::optional<fleet::RobotState> state = state_for(out, "cf02");
    if (state && state->status == fleet::AgentStatus::failsafe && !failsafe_at) {
      failsafe_at = state->stamp;
    }
  }
  ASSERT_TRUE(first_clock_step.has_value());
  EXPECT_GT(*first_clock_step, 300 * kMs);  // lost only once 0.1 s behind the clock
  EXPECT_LE(*first_clock_step, 320 * kMs);
  ASSERT_TRUE(failsafe_at.has_value());
  EXPECT_GE(*failsafe_at, 350 * kMs);  // blind: no new pose for blind_after (0.15 s)
  EXPECT_LE(*failsafe_at, 370 * kMs);
}

// Poses at 100 Hz for `robots` from `from` to `to`, heartbeats of the server every 100 ms while
// `beating(t)`; returns the statuses each robot reported, in order.
std::map<std::string, std::vector<fleet::AgentStatus>> fly(
    AgentTeam& team, const std::vector<std::string>& robots, fleet::TimeNs from, fleet::TimeNs to,
    const std::function<bool(fleet::TimeNs)>& beating, std::vector<std::string>* notes = nullptr) {
  std::map<std::string, std::vector<fleet::AgentStatus>> statuses;
  TeamOutput out;
  for (fleet::TimeNs t = from; t <= to; t += 10 * kMs) {
    out.clear();
    if (beating(t) && t % (100 * kMs) == 0) team.on_heartbeats({{"lf-server", t, 1, {}}}, t);
    team.check_server(t, out);
    std::vector<fleet::Pose> batch;
    for (const std::string& robot : robots) batch.push_back(pose_of(robot, t));
    team.on_poses_lockstep(batch, out);
    for (const fleet::RobotState& state : out.states) statuses[state.robot].push_back(state.status);
    if (notes) notes->insert(notes->end(), out.notes.begin(), out.notes.end());
  }
  return statuses;
}

TEST(AgentTeam, EveryRobotStopsWhenTheServerFallsSilentAndResumesWhenItIsBack) {
  AgentTeam team = team_of({"cf01", "cf02"});
  std::vector<std::string> notes;
  const auto beating = [](fleet::TimeNs t) { return t < 1000 * kMs || t >= 2000 * kMs; };
  auto before = fly(team, {"cf01", "cf02"}, 0, 1400 * kMs, beating, &notes);
  EXPECT_FALSE(team.server_silent()) << "0.5 s have not passed since the last heartbeat";
  auto silent = fly(team, {"cf01", "cf02"}, 1410 * kMs, 1990 * kMs, beating, &notes);
  EXPECT_TRUE(team.server_silent());
  for (const char* robot : {"cf01", "cf02"}) {
    ASSERT_FALSE(silent[robot].empty());
    EXPECT_EQ(silent[robot].back(), fleet::AgentStatus::failsafe) << robot;
  }
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("no server heartbeat"), std::string::npos) << notes.back();
  auto back = fly(team, {"cf01", "cf02"}, 2000 * kMs, 2300 * kMs, beating, &notes);
  EXPECT_FALSE(team.server_silent());
  EXPECT_EQ(back["cf01"].back(), fleet::AgentStatus::idle);
}

// A person the server reports: a cylinder at (3, 1) walking at `velocity`.
fleet::ObstacleState person_at(const Eigen::Vector3d& velocity) {
  fleet::ObstacleState person;
  person.id = "ped1";
  person.shape = fleet::ObstacleShape::cylinder;
  person.center = Eigen::Vector3d(3, 1, 0);
  person.velocity = velocity;
  return person;
}

// A silent server's people are dropped at once, since only guesses of where they went remain;
// its still obstacles are kept. The next heartbeat brings its obstacles back.
TEST(AgentTeam, ASilentServersPeopleAreDroppedAndItsStillObstaclesKept) {
  AgentTeam team = team_of({"cf01"});
  const fleet::ObstacleState person = person_at({-0.8, 0, 0});
  fleet::ObstacleState standing = person;
  standing.id = "ped2";
  standing.velocity.setZero();
  fleet::ObstacleState box = person;
  box.id = "box1";
  box.shape = fleet::ObstacleShape::box;
  const fleet::ServerHeartbeat beat{"lf-server", 0, 1, {person, standing, box}};
  TeamOutput out;
  team.on_heartbeats({beat}, 0);
  team.check_server(400 * kMs, out);
  EXPECT_EQ(team.server_obstacles().size(), 3u);
  team.check_server(600 * kMs, out);
  ASSERT_TRUE(team.server_silent());
  std::vector<std::string> kept;
  for (const auto& o : team.server_obstacles()) kept.push_back(o.id);
  EXPECT_EQ(kept, (std::vector<std::string>{"ped2", "box1"}));
  team.on_heartbeats({{"lf-server", 700 * kMs, 2, {person, box}}}, 700 * kMs);
  team.check_server(700 * kMs, out);
  EXPECT_FALSE(team.server_silent());
  EXPECT_EQ(team.server_obstacles().size(), 2u);
}

// A rogue heartbeat stamped an hour ahead, without the person, beside the server's real one:
// the real one's obstacles are kept (the newest by stamp would otherwise be the rogue's).
TEST(AgentTeam, AHeartbeatStampedAheadIsRefused) {
  AgentTeam team = team_of({"cf01"});
  const fleet::ObstacleState person = person_at(Eigen::Vector3d::Zero());
  constexpr fleet::TimeNs kNow = 500 * kMs, kHour = 3'600'000 * kMs;
  team.on_heartbeats({{"lf-server", kNow, 1, {person}}, {"rogue", kNow + kHour, 9, {}}}, kNow);
  ASSERT_EQ(team.server_obstacles().size(), 1u);
  EXPECT_EQ(team.server_obstacles()[0].id, "ped1");
  team.on_heartbeats({{"rogue", kNow + kHour, 10, {}}}, kNow + 10 * kMs);
  EXPECT_EQ(team.server_obstacles().size(), 1u) << "a rogue beat alone changes nothing";
}

TEST(AgentTeam, WithoutAServerEverHeardNoRobotWaitsForOne) {
  AgentTeam team = team_of({"cf01"});
  auto statuses = fly(team, {"cf01"}, 0, 2000 * kMs, [](fleet::TimeNs) { return false; });
  EXPECT_FALSE(team.server_silent());
  EXPECT_EQ(statuses["cf01"].back(), fleet::AgentStatus::idle);
}

// cf01 hovering at (1, 1, 1) with its commands, while a neighbour of another process reports:
// `first` once, then every 10 ms a state far away at (5, 5, 1).
std::vector<fleet::Command> hover_beside(const std::optional<fleet::RobotState>& first) {
  AgentTeam team = team_of({"cf01"});
  std::vector<fleet::Command> commands;
  for (fleet::TimeNs t = 10 * kMs; t <= 1500 * kMs; t += 10 * kMs) {
    std::vector<fleet::RobotState> states;
    if (t == 100 * kMs && first) states.push_back(*first);
    fleet::RobotState far;
    far.robot = "x9";
    far.stamp = t;
    far.position = {5, 5, 1};
    if (t > 100 * kMs) states.push_back(far);
    team.on_robot_states(states, team.clock().value_or(0));
    TeamOutput out;
    team.on_poses_lockstep({pose_of("cf01", t)}, out);
    if (auto command = command_for(out, "cf01")) commands.push_back(*command);
  }
  return commands;
}

// A neighbour's state stamped an hour ahead, or moving at 1e300 m/s, right beside cf01, is
// refused: it neither pushes cf01 away nor freezes the neighbour there, so cf01 hovers exactly as
// beside a neighbour that was always far away.
TEST(AgentTeam, ANeighboursFutureOrImplausibleStateIsRefused) {
  const std::vector<fleet::Command> clean = hover_beside(std::nullopt);
  fleet::RobotState close;
  close.robot = "x9";
  close.stamp = 100 * kMs + 3'600'000 * kMs;
  close.position = {1.25, 1, 1};
  fleet::RobotState fast = close;
  fast.stamp = 100 * kMs;
  fast.velocity = {1e300, 0, 0};
  for (const fleet::RobotState& hostile : {close, fast}) {
    const std::vector<fleet::Command> commands = hover_beside(hostile);
    ASSERT_EQ(commands.size(), clean.size());
    for (std::size_t k = 0; k < clean.size(); ++k) {
      EXPECT_EQ(commands[k].attitude.roll, clean[k].attitude.roll) << "step " << k;
      EXPECT_EQ(commands[k].attitude.pitch, clean[k].attitude.pitch) << "step " << k;
    }
  }
}

TEST(AgentTeam, RepeatedIdsAreRejected) {
  EXPECT_THROW(team_of({"cf01", "cf01"}), std::invalid_argument);
}

}  // namespace
}  // namespace lf::control

namespace lf::control {
namespace {

scenario::Scenario world_with_pole_and_box() {
  scenario::Scenario world;
  world.workspace = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 4, 2)};
  world.obstacles.push_back(world::CylinderObstacle{Eigen::Vector2d(2, 2), 0.2, 0, 2});
  world.obstacles.push_back(
      world::BoxObstacle{Eigen::Vector3d(2.5, 0.5, 0), Eigen::Vector3d(3, 1, 1)});
  return world;
}

TEST(StaticSurroundings, KeepsPolesByTheirAxisAndBoxesByTheirNearestPoint) {
  const scenario::Scenario world = world_with_pole_and_box();
  StaticSurroundings statics(world.workspace, world.obstacles, nullptr, 1.0);
  std::vector<SafetyObject> out;
  statics.near(Eigen::Vector3d(2, 1.2, 0.5), 0.1, true, out);
  bool pole = false, box = false;
  for (const SafetyObject& o : out) {
    EXPECT_EQ(o.kind, SafetyObjectKind::surface);
    if ((o.point - Eigen::Vector3d(2, 2, 0.5)).norm() < 1e-12) {
      pole = true;
      EXPECT_NEAR(o.clearance, 0.3, 1e-12);  // the pole's radius and the robot's
      EXPECT_FALSE(o.slides);
    }
    if ((o.point - Eigen::Vector3d(2.5, 1, 0.5)).norm() < 1e-12) {
      box = true;
      EXPECT_NEAR(o.clearance, 0.1, 1e-12);
      EXPECT_TRUE(o.slides);
    }
  }
  EXPECT_TRUE(pole);
  EXPECT_TRUE(box);
  // The floor, 0.5 m below, is there unless the robot lands; the far walls are out of range.
  const auto floor = [](const std::vector<SafetyObject>& objects) {
    return std::count_if(objects.begin(), objects.end(), [](const SafetyObject& o) {
      return o.point.z() == 0 && o.slides && o.clearance == 0.1;
    });
  };
  EXPECT_GE(floor(out), 1);
  statics.near(Eigen::Vector3d(2, 1.2, 0.5), 0.1, false, out);
  EXPECT_EQ(
      std::count_if(out.begin(), out.end(),
                    [](const SafetyObject& o) { return o.point == Eigen::Vector3d(2, 1.2, 0); }),
      0);
}

TEST(StaticSurroundings, OnePointPerConeOfDirections) {
  scenario::Scenario world;
  world.workspace = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 10, 0)};
  for (int i = 0; i < 20; ++i)  // a wall of small boxes in a row, 0.6 m away
    world.obstacles.push_back(world::BoxObstacle{Eigen::Vector3d(5.6, 4 + 0.1 * i, 0),
                                                 Eigen::Vector3d(5.7, 4.1 + 0.1 * i, 0)});
  StaticSurroundings statics(world.workspace, world.obstacles, nullptr, 1.0);
  std::vector<SafetyObject> out;
  statics.near(Eigen::Vector3d(5, 5, 0), 0.2, true, out);
  EXPECT_LE(out.size(), StaticSurroundings::kMaxPoints);
  EXPECT_GE(out.size(), 2u);  // the nearest, and ones at the sides of its cone
  EXPECT_TRUE(std::any_of(out.begin(), out.end(), [](const SafetyObject& o) {
    return (o.point - Eigen::Vector3d(5.6, 5, 0)).norm() < 1e-9;
  }));
}

// lf-agent --fleet on a mixed fleet: each robot runs as its own kind, with its own radius and a
// top speed a little above its own max_speed (1.25 times), not the fleet's travel distance.
TEST(AgentOptions, AMixedFleetsRobotsEachGetTheirOwnKindRadiusAndTopSpeed) {
  const std::string fleet = LF_SOURCE_DIR "/examples/mixed_arena.json";
  const char* argv[] = {"lf-agent", "--fleet", fleet.c_str()};
  const std::optional<AgentNodeOptions> options = parse_agent_options(3, argv);
  ASSERT_TRUE(options);
  std::map<std::string, TeamRobot> robots;
  for (const TeamRobot& robot : options->robots) robots[robot.id] = robot;
  ASSERT_EQ(robots.size(), 6u);
  EXPECT_EQ(robots["ug1"].kind, fleet::RobotKind::ground);
  EXPECT_EQ(robots["sm1"].kind, fleet::RobotKind::multirotor);
  AgentTeam team(options->robots, options->multirotor, options->ground, options->team);
  team.set_static_world(*options->world);
  const auto expect = [&](const char* id, fleet::RobotKind kind, double radius, double speed) {
    const AgentParameters* parameters = team.parameters_of(id);
    ASSERT_NE(parameters, nullptr) << id;
    EXPECT_EQ(parameters->kind, kind) << id;
    EXPECT_DOUBLE_EQ(parameters->radius, radius) << id;
    EXPECT_NEAR(parameters->safety.max_speed, 1.25 * speed, 1e-12) << id;
  };
  expect("mr1", fleet::RobotKind::multirotor, 0.3, 0.7);
  expect("sm2", fleet::RobotKind::multirotor, 0.1, 1.2);
  expect("ug2", fleet::RobotKind::ground, 0.25, 0.5);
  EXPECT_EQ(team.parameters_of("nobody"), nullptr);
}

}  // namespace
}  // namespace lf::control
