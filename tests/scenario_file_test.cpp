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

}  // namespace
}  // namespace lf::scenario
