// The fleet simulator as its owner uses it: commands under zero-order hold, lock-step and
// real-time advancing, motion-capture latency, determinism per seed, the collision summary and
// the recording that lf-plan's solution and instance readers accept.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/io/instance_json.hpp"
#include "scenario/scenario_file.hpp"
#include "sim_fleet/fleet_simulator.hpp"

namespace lf::sim {
namespace {

constexpr fleet::TimeNs kMs = 1'000'000;
using V3 = Eigen::Vector3d;

RobotSpec robot(const std::string& id, fleet::RobotKind kind, const V3& start) {
  RobotSpec spec;
  spec.id = id;
  spec.kind = kind;
  spec.radius = 0.15;
  spec.start = start;
  return spec;
}

fleet::Command ground_command(const std::string& id, double vx, double vy) {
  fleet::Command command;
  command.robot = id;
  command.kind = fleet::RobotKind::ground;
  command.velocity.velocity = {vx, vy};
  return command;
}

fleet::Command attitude_command(const std::string& id, double roll, double pitch, double thrust) {
  fleet::Command command;
  command.robot = id;
  command.kind = fleet::RobotKind::multirotor;
  command.attitude.roll = roll;
  command.attitude.pitch = pitch;
  command.attitude.thrust = thrust;
  return command;
}

MotionCaptureParams noiseless(fleet::TimeNs latency) {
  MotionCaptureParams params;
  params.position_std = 0.0;
  params.orientation_std = 0.0;
  params.latency = latency;
  return params;
}

// A mixed fleet in a 6 x 6 x 2 arena with a pole, a box and a pedestrian; gusts, noise and mass
// mismatch all on, so determinism is tested where it is hardest.
FleetConfig mixed_fleet(std::uint64_t seed) {
  FleetConfig config;
  config.environment.workspace = {V3(0, 0, 0), V3(6, 6, 2)};
  config.environment.obstacles = {world::CylinderObstacle{{3.0, 3.0}, 0.2, 0.0, 2.0},
                                  world::BoxObstacle{{4.5, 0.5, 0.0}, {5.0, 1.0, 2.0}}};
  config.environment.agent_radius = 0.15;
  config.environment.agents = {{"cf01", V3(0.5, 0.5, 1.0), V3(5.5, 5.5, 1.0)}};
  config.robots = {robot("cf01", fleet::RobotKind::multirotor, {0.5, 0.5, 1.0}),
                   robot("cf02", fleet::RobotKind::multirotor, {0.5, 1.5, 1.0}),
                   robot("cf03", fleet::RobotKind::multirotor, {0.5, 2.5, 0.0}),
                   robot("rm01", fleet::RobotKind::ground, {1.5, 5.0, 0.0}),
                   robot("rm02", fleet::RobotKind::ground, {2.5, 5.0, 0.0})};
  ScriptedObstacleSpec person;
  person.id = "person";
  person.waypoints = {{1.0, 4.0, 0.0}, {5.0, 4.0, 0.0}};
  person.speed = 0.8;
  config.scripted_obstacles = {person};
  config.wind.gust_std = 0.3;
  config.mass_mismatch = 0.05;
  config.robots[1].mass_mismatch = -0.08;
  config.seed = seed;
  return config;
}

// Drives the mixed fleet in lock-step for `seconds` with commands that depend on time only.
struct DrivenRun {
  std::vector<TrueState> states;
  std::vector<fleet::Pose> poses;
};
DrivenRun drive(std::uint64_t seed, double seconds) {
  FleetSimulator simulator(mixed_fleet(seed));
  DrivenRun run;
  const double hover = 0.034 * fleet::kGravity;
  for (int tick = 0; tick < static_cast<int>(seconds * 100); ++tick) {
    const double t = tick * 0.01;
    simulator.set_command(attitude_command("cf01", 0.05 * std::sin(t), 0.05, hover * 1.01));
    simulator.set_command(attitude_command("cf02", -0.05, 0.0, hover));
    simulator.set_command(attitude_command("cf03", 0.0, 0.0, 1.3 * hover));
    simulator.set_command(ground_command("rm01", 0.5, -0.2 * t));
    simulator.set_command(ground_command("rm02", -0.3, 0.1));
    simulator.advance(10 * kMs);
    for (fleet::Pose& pose : simulator.poses_due()) run.poses.push_back(std::move(pose));
  }
  run.states = simulator.true_states();
  return run;
}

TEST(FleetSimulator, SameSeedSameTrajectoryOtherSeedAnother) {
  const DrivenRun a = drive(3, 2.0), b = drive(3, 2.0), c = drive(4, 2.0);
  ASSERT_EQ(a.states.size(), 5u);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    EXPECT_EQ(a.states[i].position, b.states[i].position) << a.states[i].id;
    EXPECT_EQ(a.states[i].velocity, b.states[i].velocity) << a.states[i].id;
  }
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].robot, b.poses[i].robot);
    EXPECT_EQ(a.poses[i].stamp, b.poses[i].stamp);
    EXPECT_EQ(a.poses[i].position, b.poses[i].position);
    EXPECT_EQ(a.poses[i].orientation.coeffs(), b.poses[i].orientation.coeffs());
  }
  EXPECT_NE(a.states[0].position, c.states[0].position);  // other gusts
  EXPECT_NE(a.poses[0].position, c.poses[0].position);    // other noise
  // Ground robots feel neither wind nor seed: only the noise of their poses differs.
  EXPECT_EQ(a.states[3].position, c.states[3].position);
}

TEST(FleetSimulator, MassMismatchAndHoverUntilTheFirstCommand) {
  FleetConfig config = mixed_fleet(1);
  config.wind = {};
  FleetSimulator simulator(config);
  EXPECT_NEAR(simulator.true_state("cf01")->true_mass, 0.034 * 1.05, 1e-15);
  EXPECT_NEAR(simulator.true_state("cf02")->true_mass, 0.034 * 0.92, 1e-15);
  EXPECT_TRUE(simulator.true_state("cf03")->landed);
  config.mass_mismatch = 0.0;
  config.robots[1].mass_mismatch.reset();
  FleetSimulator exact(config);
  exact.advance(2000 * kMs);
  // In the air without a command it holds nominal hover; on the floor it stays there.
  EXPECT_NEAR((exact.true_state("cf01")->position - V3(0.5, 0.5, 1.0)).norm(), 0.0, 1e-6);
  EXPECT_EQ(exact.true_state("cf03")->position, V3(0.5, 2.5, 0.0));
  EXPECT_FALSE(exact.true_state("cf01")->last_command.has_value());
}

TEST(FleetSimulator, CommandsAreHeldAndGroundRobotsStopAfterTheTimeout) {
  FleetSimulator simulator(mixed_fleet(1));
  EXPECT_FALSE(simulator.set_command(ground_command("nobody", 1, 0)));
  EXPECT_FALSE(simulator.set_command(ground_command("cf01", 1, 0)));  // wrong kind
  EXPECT_FALSE(simulator.set_command(ground_command("rm01", std::nan(""), 0)));
  EXPECT_TRUE(simulator.set_command(attitude_command("cf02", 0, 0.1, 0.034 * fleet::kGravity)));
  for (int tick = 0; tick < 10; ++tick) {
    EXPECT_TRUE(simulator.set_command(ground_command("rm01", 0.4, 0)));
    simulator.advance(100 * kMs);
  }
  EXPECT_NEAR(simulator.true_state("rm01")->velocity.x(), 0.4, 1e-3);
  EXPECT_EQ(simulator.true_state("rm01")->last_command, 900 * kMs);
  simulator.advance(2500 * kMs);  // 2.6 s since the last command, timeout 0.5 s
  EXPECT_NEAR(simulator.true_state("rm01")->velocity.norm(), 0.0, 1e-6);
  // The multirotor still holds its 3.5 s old pitch: it keeps accelerating along x.
  const TrueState cf02 = *simulator.true_state("cf02");
  EXPECT_NEAR(cf02.pitch, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(cf02.thrust, 0.034 * fleet::kGravity);
  EXPECT_GT(cf02.acceleration.x(), 0.1);
  EXPECT_GT(cf02.velocity.x(), 1.0);
}

TEST(FleetSimulator, AdvanceToKeepsTheRemainderForTheNextCall) {
  FleetSimulator simulator(mixed_fleet(1));
  simulator.advance_to(1'500'000);
  EXPECT_EQ(simulator.now(), 1 * kMs);
  simulator.advance(1'500'000);
  EXPECT_EQ(simulator.now(), 3 * kMs);
  simulator.advance_to(2 * kMs);  // the past: nothing happens
  EXPECT_EQ(simulator.now(), 3 * kMs);
  simulator.advance(1'500'000);
  EXPECT_EQ(simulator.now(), 4 * kMs);
}

TEST(FleetSimulator, RealTimeStartOnTheEpochClock) {
  FleetConfig config = mixed_fleet(1);
  config.start_time = 1'700'000'000'000'000'000;  // some unix time
  FleetSimulator simulator(config);
  simulator.advance_to(config.start_time + 55 * kMs + 300);
  EXPECT_EQ(simulator.now(), config.start_time + 55 * kMs);
  const std::vector<fleet::Pose> poses = simulator.poses_due();  // 100 Hz, 10 ms latency
  ASSERT_EQ(poses.size(), 5u * 5);
  EXPECT_EQ(poses.back().stamp, config.start_time + 40 * kMs);
}

TEST(FleetSimulator, PosesCarryTheDelayedTruePosition) {
  FleetConfig config;
  config.robots = {robot("rm01", fleet::RobotKind::ground, {0, 0, 0})};
  config.motion_capture = noiseless(30 * kMs);
  config.motion_capture.rate_hz = 200.0;
  FleetSimulator simulator(config);
  std::map<fleet::TimeNs, V3> history{{0, V3::Zero()}};  // the true position per stamp
  int checked = 0;
  for (int ms = 1; ms <= 1000; ++ms) {
    simulator.set_command(ground_command("rm01", 1.0, 0.5));
    simulator.advance(kMs);
    history[simulator.now()] = simulator.true_state("rm01")->position;
    for (const fleet::Pose& pose : simulator.poses_due()) {
      ASSERT_EQ(pose.stamp, simulator.now() - 30 * kMs);
      EXPECT_EQ(pose.position, history.at(pose.stamp));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 195);                    // stamps 0, 5, .. 970 ms
  EXPECT_GT(history.at(970 * kMs).x(), 0.5);  // it did move, so the delay is visible
  EXPECT_TRUE(simulator.set_tracked("rm01", false));
  EXPECT_FALSE(simulator.set_tracked("nobody", false));
  simulator.advance(200 * kMs);
  simulator.poses_due();  // the samples taken before the loss
  simulator.advance(200 * kMs);
  EXPECT_TRUE(simulator.poses_due().empty());
}

TEST(FleetSimulator, MonitorSeesARobotPairCollisionOnce) {
  FleetConfig config;
  config.robots = {robot("rm01", fleet::RobotKind::ground, {0, 0, 0}),
                   robot("rm02", fleet::RobotKind::ground, {2, 0, 0})};
  config.environment.obstacles = {world::BoxObstacle{{0.9, 1.0, -1.0}, {1.1, 2.0, 1.0}}};
  FleetSimulator simulator(config);
  for (int tick = 0; tick < 300; ++tick) {
    simulator.set_command(ground_command("rm01", 0.5, 0));
    simulator.set_command(ground_command("rm02", -0.5, 0));
    simulator.advance(10 * kMs);
  }
  const MonitorSummary& summary = simulator.summary();
  EXPECT_EQ(summary.robot_robot_collisions, 1);
  EXPECT_EQ(summary.robot_obstacle_collisions, 0);
  EXPECT_LT(summary.min_robot_distance, 0.2);
  ASSERT_EQ(simulator.monitor().events().size(), 1u);
  EXPECT_EQ(simulator.monitor().events()[0].robot, "rm01");
  EXPECT_EQ(simulator.monitor().events()[0].other, "rm02");
  EXPECT_NEAR(summary.min_obstacle_distance, 1.0, 1e-9);  // at the start, from (0, 0, 0)
}

TEST(FleetSimulator, RecordingReadsAsASolutionWithTheInstanceAndPedestrians) {
  FleetSimulator simulator(mixed_fleet(9));
  for (int tick = 0; tick < 100; ++tick) {
    simulator.set_command(ground_command("rm01", 0.3, 0.0));
    simulator.advance(10 * kMs);
  }
  const nlohmann::json recording = nlohmann::json::parse(simulator.recording_json().dump());
  const planner::Solution solution = planner::parse_solution(recording.dump());
  EXPECT_TRUE(solution.solved);
  ASSERT_EQ(solution.agents, 5u);
  ASSERT_EQ(solution.paths.size(), 5u);
  EXPECT_EQ(solution.ids, (std::vector<std::string>{"cf01", "cf02", "cf03", "rm01", "rm02"}));
  EXPECT_EQ(solution.makespan, 10);
  for (std::size_t i = 0; i < 5; ++i) {
    ASSERT_EQ(solution.paths[i].size(), 11u);  // 0, 0.1 .. 1.0 s at 10 Hz
    EXPECT_NEAR((solution.paths[i][0] - simulator.config().robots[i].start).norm(), 0.0, 1e-6);
  }
  EXPECT_NEAR((solution.paths[3].back() - simulator.true_state("rm01")->position).norm(), 0.0,
              1e-6);
  EXPECT_EQ(recording["sample_period_ms"], 100.0);
  EXPECT_EQ(recording["times_ms"].size(), 11u);
  EXPECT_EQ(recording["times_ms"].back(), 1000.0);

  const planner::Instance instance = planner::parse_instance(recording["instance"].dump());
  EXPECT_EQ(instance.obstacles.size(), 2u);
  ASSERT_EQ(instance.agents.size(), 5u);
  EXPECT_EQ(instance.agents[0].goal, V3(5.5, 5.5, 1.0));  // from the environment's agent
  EXPECT_EQ(instance.agents[4].goal, V3(2.5, 5.0, 0.0));  // none given: its start
  EXPECT_DOUBLE_EQ(instance.agent_radius, 0.15);

  const nlohmann::json& people = recording["scripted_obstacles"];
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0]["id"], "person");
  EXPECT_EQ(people[0]["type"], "cylinder");
  ASSERT_EQ(people[0]["positions"].size(), 11u);
  EXPECT_NEAR(people[0]["positions"][10][0].get<double>(), 1.8, 1e-6);  // 0.8 m/s for 1 s
  EXPECT_TRUE(recording["collisions"]["events"].is_array());
  EXPECT_EQ(recording["seed"], 9u);
}

TEST(FleetSimulator, PublishesTheScriptedObstacles) {
  FleetSimulator simulator(mixed_fleet(1));
  simulator.advance(2500 * kMs);
  const std::vector<MovingObstacleSighting> moving = simulator.moving_obstacles();
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_EQ(moving[0].id, "person");
  const auto& shape = std::get<world::CylinderObstacle>(moving[0].shape);
  EXPECT_NEAR((shape.center - Eigen::Vector2d(3.0, 4.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((moving[0].velocity - V3(0.8, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(FleetSimulator, ConfigFromAnInstanceAndValidation) {
  scenario::Scenario planar;
  planar.workspace = {V3(0, 0, 0), V3(6, 6, 0)};
  planar.agent_radius = 0.2;
  planar.agents = {{"rm01", V3(1, 1, 0), V3(5, 5, 0)}, {"rm02", V3(1, 2, 0), V3(5, 4, 0)}};
  const FleetConfig config = fleet_config_for(planar);
  ASSERT_EQ(config.robots.size(), 2u);
  EXPECT_EQ(config.robots[1].kind, fleet::RobotKind::ground);
  EXPECT_DOUBLE_EQ(config.robots[1].radius, 0.2);
  EXPECT_NO_THROW(FleetSimulator{config});

  FleetConfig repeated = config;
  repeated.robots[1].id = "rm01";
  EXPECT_THROW(FleetSimulator{repeated}, std::invalid_argument);
  FleetConfig odd_period = config;
  odd_period.record_period = 1'500'000;
  EXPECT_THROW(FleetSimulator{odd_period}, std::invalid_argument);
  FleetConfig weightless = mixed_fleet(1);
  weightless.robots[0].mass_mismatch = -1.0;
  EXPECT_THROW(FleetSimulator{weightless}, std::invalid_argument);
}

// A mixed fleet file's robots are simulated each as its own body and kind: ground robots as
// ground robots, which stay on their plane.
TEST(FleetSimulator, AMixedFleetsRobotsAreEachTheirOwnKindAndSize) {
  const FleetConfig config =
      fleet_config_for(scenario::read_scenario_file(LF_SOURCE_DIR "/examples/mixed_arena.json"));
  std::map<std::string, RobotSpec> by_id;
  for (const RobotSpec& robot : config.robots) by_id[robot.id] = robot;
  ASSERT_EQ(by_id.size(), 6u);
  EXPECT_EQ(by_id["mr1"].kind, fleet::RobotKind::multirotor);
  EXPECT_DOUBLE_EQ(by_id["mr1"].radius, 0.3);
  EXPECT_DOUBLE_EQ(by_id["sm1"].radius, 0.1);
  EXPECT_EQ(by_id["ug1"].kind, fleet::RobotKind::ground);
  EXPECT_DOUBLE_EQ(by_id["ug1"].radius, 0.25);
  EXPECT_DOUBLE_EQ(by_id["ug1"].height, 0.4);
  FleetSimulator simulator(config);
  simulator.advance(1'000'000'000);
  for (const TrueState& state : simulator.true_states()) {
    EXPECT_EQ(state.kind, by_id[state.id].kind) << state.id;
    if (state.kind == fleet::RobotKind::ground) {
      EXPECT_NEAR(state.position.z(), 0.2, 1e-9) << state.id;
    }
  }
  EXPECT_EQ(simulator.summary().breaches(), 0);
}

}  // namespace
}  // namespace lf::sim
