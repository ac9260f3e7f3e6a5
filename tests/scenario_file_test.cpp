// scenario/: fleet files read as the agents, the simulator and lf-missiond read them (without the
// planner), the same errors as the planner's reader, the seeded arenas and their determinism.
#include "scenario/scenario_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bench/arena_instances.hpp"
#include "planner/io/instance_json.hpp"
#include "planner/io/instance_scenario.hpp"
#include "planner/step_dynamics.hpp"
#include "scenario/arena_generator.hpp"
#include "tests/support/fleet_equality.hpp"
#include "world/robot_body.hpp"

namespace lf::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = fs::path(LF_SOURCE_DIR) / "examples";

constexpr const char* kFleetText = R"({
  "workspace": {"min": [0, 0, 0], "max": [6, 6, 2]},
  "obstacles": [{"type": "cylinder", "center": [1.5, 2.0], "radius": 0.2, "z": [0, 2]}],
  "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2,
  "agents": [{"id": "cf01", "start": [0.5, 0.5, 1.0], "goal": [5.5, 5.5, 1.0], "hold": true}]
})";

// The message of the ScenarioError that parsing `text` throws, or a test failure.
std::string scenario_error(const std::string& text) {
  try {
    parse_scenario(text);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << text;
  return "";
}

TEST(ScenarioFile, ReadsAFleetAsItsContent) {
  const Scenario fleet = read_scenario_file(kExamples / "arena16.json");
  EXPECT_EQ(fleet.agents.size(), 16u);
  EXPECT_EQ(fleet.agents.front().id, "cf01");
  EXPECT_GT(fleet.agent_radius, 0);
  EXPECT_FALSE(fleet.workspace.planar());
  EXPECT_FALSE(fleet.octomap);

  const Scenario planar = read_scenario_file(kExamples / "planar8.json");
  EXPECT_TRUE(planar.workspace.planar());
  const Scenario mapped = read_scenario_file(kExamples / "arena_map.json");
  EXPECT_TRUE(mapped.octomap);  // loaded relative to the file
}

TEST(ScenarioFile, LeavesOutWhatTheFileLeavesOut) {
  const Scenario fleet = parse_scenario(kFleetText);
  EXPECT_TRUE(fleet.agents[0].hold);
  EXPECT_EQ(fleet.agents[0].velocity, Vec3::Zero());
  EXPECT_DOUBLE_EQ(fleet.step_duration, 0.2);
  EXPECT_DOUBLE_EQ(fleet.prediction_horizon, 5.0);
  EXPECT_FALSE(fleet.max_acceleration);  // the planner applies its kind's default
  EXPECT_DOUBLE_EQ(planner::to_instance(fleet).max_acceleration,
                   planner::default_max_acceleration(false));

  const std::string kinematic =
      std::string(kFleetText).insert(1, R"("max_acceleration": {"ground": 1.5},)");
  EXPECT_FALSE(parse_scenario(kinematic).max_acceleration);  // not this workspace's kind
  const std::string given = std::string(kFleetText).insert(1, R"("max_acceleration": 0,)");
  EXPECT_EQ(parse_scenario(given).max_acceleration, 0.0);
}

TEST(ScenarioFile, WritesWhatItReads) {
  const Scenario fleet = read_scenario_file(kExamples / "arena16.json");
  const Scenario again = parse_scenario(scenario_to_json(fleet));
  EXPECT_EQ(scenario_to_json(again), scenario_to_json(fleet));
  ASSERT_EQ(again.agents.size(), fleet.agents.size());
  EXPECT_EQ(again.agents[3].goal, fleet.agents[3].goal);
}

TEST(ScenarioFile, ErrorsAreThePlannersLines) {
  const std::string bad =
      R"({"workspace": {"min": [0, 0, 0], "max": [6, 6, 2]}, "agent_radius": "nan"})";
  EXPECT_EQ(scenario_error(bad), "agent_radius: expected a finite number, got string \"nan\"");
  try {
    planner::parse_instance(bad);
    ADD_FAILURE() << "the planner's reader accepted it";
  } catch (const planner::InstanceError& error) {
    EXPECT_EQ(std::string(error.what()), scenario_error(bad));
  }
  const std::string malformed = scenario_error("{");
  EXPECT_TRUE(malformed.starts_with("malformed JSON: ")) << malformed;
  EXPECT_NE(malformed.find("line 1"), std::string::npos) << malformed;
  try {
    read_scenario_file(kExamples / "no_such_fleet.json");
    ADD_FAILURE() << "read a file that is not there";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(std::string(error.what()),
              "cannot read '" + (kExamples / "no_such_fleet.json").string() + "' (no such file)");
  }
}

// ---- Mixed fleets ----

constexpr const char* kMixedText = R"({
  "workspace": {"min": [0, 0, 0], "max": [6, 6, 2]},
  "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2, "step_duration": 0.25,
  "max_acceleration": {"multirotor": 2.5, "ground": 1},
  "agents": [{"id": "cf01", "start": [0.5, 0.5, 1.0], "goal": [5.5, 5.5, 1.0],
              "radius": 0.1, "max_speed": 1.5, "kind": "multirotor"},
             {"id": "ugv1", "kind": "ground", "start": [0.5, 3, 0.2], "goal": [5.5, 3, 0.2],
              "radius": 0.3, "height": 0.5, "velocity": [0.1, 0, 0]}]
})";

// kMixedText with the first occurrence of `from` replaced by `to`.
std::string mixed(const std::string& from, const std::string& to) {
  std::string text = kMixedText;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(ScenarioMixedFleet, ReadsEachAgentsBodyAndWritesItBack) {
  const Scenario fleet = parse_scenario(kMixedText);
  ASSERT_EQ(fleet.agents.size(), 2u);
  const Scenario::Agent& flyer = fleet.agents[0];
  const Scenario::Agent& rover = fleet.agents[1];
  EXPECT_EQ(flyer.radius, 0.1);
  EXPECT_EQ(flyer.max_speed, 1.5);
  EXPECT_EQ(flyer.kind, world::RobotKind::multirotor);
  EXPECT_FALSE(flyer.height);
  EXPECT_EQ(rover.kind, world::RobotKind::ground);
  EXPECT_EQ(rover.height, 0.5);
  EXPECT_FALSE(rover.max_speed);
  EXPECT_EQ(fleet.max_acceleration, 2.5);  // the workspace's kind's
  EXPECT_EQ(fleet.multirotor_max_acceleration, 2.5);
  EXPECT_EQ(fleet.ground_max_acceleration, 1.0);

  const std::string json = scenario_to_json(fleet);
  const Scenario again = parse_scenario(json);
  test::expect_same_agents_and_limits(fleet, again);
  EXPECT_EQ(scenario_to_json(again), json);
  // Through the planner's instance and back: the same fields.
  test::expect_same_agents_and_limits(fleet, planner::to_scenario(planner::to_instance(fleet)));

  const Scenario uniform = parse_scenario(kFleetText);
  EXPECT_EQ(scenario_to_json(uniform).find("kind"), std::string::npos);  // written only when set
}

TEST(ScenarioMixedFleet, TheInstanceResolvesEachAgentsBody) {
  const planner::Instance instance = planner::to_instance(parse_scenario(kMixedText));
  EXPECT_TRUE(instance.mixed());
  EXPECT_DOUBLE_EQ(instance.step_of(0), 1.5 * 0.25);
  EXPECT_DOUBLE_EQ(instance.step_of(1), 0.2);
  EXPECT_EQ(instance.body_of(1), (world::RobotBody{world::RobotKind::ground, 0.3, 0.5}));
  EXPECT_EQ(planner::max_acceleration_of(instance, world::RobotKind::ground), 1.0);
  EXPECT_EQ(planner::max_acceleration_of(instance, world::RobotKind::multirotor), 2.5);
}

TEST(ScenarioMixedFleet, AnUnknownKindIsNamed) {
  EXPECT_EQ(scenario_error(mixed(R"("kind": "ground")", R"("kind": "boat")")),
            "agents[1] (ugv1).kind: unknown robot kind 'boat' (expected multirotor or ground)");
  EXPECT_EQ(scenario_error(mixed(R"("kind": "ground")", R"("kind": 1)")),
            "agents[1] (ugv1).kind: expected a string, got 1");
  // A hostile kind is shown escaped, so the error stays one line.
  EXPECT_EQ(
      scenario_error(mixed(R"("kind": "ground")", R"("kind": "bo\nat")")),
      R"(agents[1] (ugv1).kind: unknown robot kind '"bo\nat"' (expected multirotor or ground))");
}

TEST(ScenarioMixedFleet, APlanarWorkspaceHoldsGroundRobotsOnly) {
  std::string planar = kFleetText;
  planar.replace(planar.find("[6, 6, 2]"), 9, "[6, 6, 0]");
  const std::string flyer =
      std::string(planar).insert(planar.find("\"hold\""), R"("kind": "multirotor", )");
  EXPECT_EQ(scenario_error(flyer),
            "agents[0] (cf01).kind: a planar workspace holds ground robots only");
  const std::string rover = std::string(planar).insert(planar.find("\"hold\""), R"("height": 1, )");
  EXPECT_EQ(parse_scenario(rover).agents[0].height, 1.0);  // a planar fleet's robots are ground
}

TEST(ScenarioMixedFleet, ARadiusIsPositive) {
  EXPECT_EQ(scenario_error(mixed(R"("radius": 0.1)", R"("radius": 0)")),
            "agents[0] (cf01).radius: must be positive, got 0");
  EXPECT_EQ(scenario_error(mixed(R"("radius": 0.1)", R"("radius": "big")")),
            "agents[0] (cf01).radius: expected a finite number, got string \"big\"");
}

TEST(ScenarioMixedFleet, ARadiusFitsTheWorkspace) {
  EXPECT_EQ(scenario_error(mixed(R"("radius": 0.3)", R"("radius": 4)")),
            "agents[1] (ugv1).radius: 2 * 4 m is wider than the workspace in x (6 m)");
  // A multirotor needs the height too; a ground robot does not.
  EXPECT_EQ(scenario_error(mixed(R"("radius": 0.1)", R"("radius": 1.5)")),
            "agents[0] (cf01).radius: 2 * 1.5 m is wider than the workspace in z (2 m)");
  EXPECT_EQ(parse_scenario(mixed(R"("radius": 0.3)", R"("radius": 1.5)")).agents[1].radius, 1.5);
}

TEST(ScenarioMixedFleet, TheFleetsRadiusFitsTheWorkspace) {
  EXPECT_EQ(scenario_error(mixed(R"("agent_radius": 0.2)", R"("agent_radius": 3.5)")),
            "agent_radius: 2 * 3.5 m is wider than the workspace in x (6 m)");
  // In z only when a multirotor takes it.
  const std::string tall = mixed(R"("agent_radius": 0.2)", R"("agent_radius": 1.5)");
  EXPECT_NO_THROW(parse_scenario(tall));
  std::string taken = mixed(R"("radius": 0.1, )", "");  // cf01 takes the fleet's radius
  taken.replace(taken.find(R"("agent_radius": 0.2)"), 19, R"("agent_radius": 1.5)");
  EXPECT_EQ(scenario_error(taken),
            "agent_radius: 2 * 1.5 m is wider than the workspace in z (2 m)");
}

TEST(ScenarioMixedFleet, AMaxSpeedIsPositive) {
  EXPECT_EQ(scenario_error(mixed(R"("max_speed": 1.5)", R"("max_speed": -1)")),
            "agents[0] (cf01).max_speed: must be positive, got -1");
}

TEST(ScenarioMixedFleet, OnlyAGroundRobotHasAHeight) {
  EXPECT_EQ(scenario_error(mixed(R"("max_speed": 1.5)", R"("max_speed": 1.5, "height": 1)")),
            "agents[0] (cf01).height: only a ground robot has a height (this one is a multirotor)");
  EXPECT_EQ(scenario_error(mixed(R"("height": 0.5)", R"("height": [0.5])")),
            "agents[1] (ugv1).height: expected a finite number, got an array");
}

TEST(ScenarioMixedFleet, AGroundRobotsTopIsNotBelowItsStart) {
  EXPECT_EQ(scenario_error(mixed(R"("height": 0.5)", R"("height": 0.1)")),
            "agents[1] (ugv1).height: must not be below the start's z 0.2, got 0.1");
}

TEST(ScenarioMixedFleet, AGroundRobotStaysInThePlaneOfItsStart) {
  EXPECT_EQ(scenario_error(mixed("[5.5, 3, 0.2]", "[5.5, 3, 1]")),
            "agents[1] (ugv1).goal[2]: a ground robot stays in the plane of its start (z 0.2), "
            "got 1");
  EXPECT_EQ(scenario_error(mixed("[0.1, 0, 0]", "[0.1, 0, 0.5]")),
            "agents[1] (ugv1).velocity[2]: a ground robot stays in the plane of its start (z "
            "velocity 0), got 0.5");
  // Numbers that differ are shown differing.
  EXPECT_EQ(scenario_error(mixed("[5.5, 3, 0.2]", "[5.5, 3, 0.2000001]")),
            "agents[1] (ugv1).goal[2]: a ground robot stays in the plane of its start (z 0.2), "
            "got 0.2000001");
}

TEST(ScenarioMixedFleet, AnUnknownKindOfAccelerationIsNamed) {
  EXPECT_EQ(scenario_error(mixed(R"("ground": 1})", R"("boat": 1})")),
            "max_acceleration.boat: unknown robot kind (expected multirotor or ground)");
}

TEST(ScenarioArena, TheSameSeedGivesTheSameArena) {
  ArenaSpec spec;
  spec.agents = 6;
  const GeneratedArena first = sample_arena(spec, 42);
  const GeneratedArena again = sample_arena(spec, 42);
  const GeneratedArena other = sample_arena(spec, 43);
  ASSERT_TRUE(first.ok()) << first.error;
  ASSERT_TRUE(again.ok() && other.ok());
  EXPECT_EQ(scenario_to_json(*first.scenario), scenario_to_json(*again.scenario));
  EXPECT_NE(scenario_to_json(*first.scenario), scenario_to_json(*other.scenario));
  EXPECT_EQ(first.scenario->agents.size(), 6u);
  EXPECT_EQ(first.scenario->agents[5].id, agent_id(5));
  EXPECT_EQ(first.scenario->max_acceleration, 0.0);  // kinematic, as the planner benchmark plans
}

TEST(ScenarioArena, TheBenchmarksInstanceIsTheArenaValidated) {
  ArenaSpec spec;
  spec.agents = 4;
  const bench::GeneratedInstance generated = bench::generate_arena(spec, 7);
  ASSERT_TRUE(generated.ok()) << generated.error;
  const GeneratedArena arena = sample_arena(spec, 7);
  EXPECT_EQ(planner::instance_to_json(*generated.instance), scenario_to_json(*arena.scenario));

  spec.poles = -1;
  EXPECT_FALSE(sample_arena(spec, 7).ok());
  EXPECT_FALSE(bench::generate_arena(spec, 7).ok());
}

// A mixed arena: each group's robots with their own radius, speed and kind, ground robots in
// their plane, every pair of bodies apart, and the instance validated.
TEST(ScenarioArena, AMixedArenaPlacesEachGroupsBodiesApart) {
  ArenaSpec spec;
  spec.agents = 12;
  spec.groups = {{.count = 3, .radius = 0.3, .max_speed = 0.7},
                 {.count = 3,
                  .radius = 0.25,
                  .max_speed = 0.5,
                  .kind = world::RobotKind::ground,
                  .height = 0.4,
                  .z = 0.2},
                 {.count = 6, .radius = 0.1, .max_speed = 1.2}};
  const bench::GeneratedInstance generated = bench::generate_arena(spec, 3);
  ASSERT_TRUE(generated.ok()) << generated.error;
  const planner::Instance& instance = *generated.instance;
  EXPECT_TRUE(instance.mixed());
  for (std::size_t i = 0; i < 12; ++i) {
    const auto& agent = instance.agents[i];
    EXPECT_EQ(instance.radius_of(i), i < 3 ? 0.3 : i < 6 ? 0.25 : 0.1);
    if (i >= 3 && i < 6) {
      EXPECT_EQ(instance.kind_of(i), world::RobotKind::ground);
      EXPECT_EQ(agent.start.z(), 0.2);
      EXPECT_EQ(agent.goal.z(), 0.2);
    }
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_TRUE(world::bodies_apart(instance.body_of(i), agent.start, instance.body_of(j),
                                      instance.agents[j].start));
      EXPECT_TRUE(world::bodies_apart(instance.body_of(i), agent.goal, instance.body_of(j),
                                      instance.agents[j].goal));
    }
  }
  spec.agents = 13;  // the groups hold 12
  EXPECT_EQ(sample_arena(spec, 3).error, "the groups' robots do not add up to the agent count");
}

}  // namespace
}  // namespace lf::scenario
