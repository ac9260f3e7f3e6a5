// lf-bench-loop's ground truth beside its collisions: a short real run (16 robots, 4 pedestrians)
// whose JSON reports the envelope breaches per kind, the contacts with people and those the robots
// are at fault for, and the smallest distances to robots, obstacles and pedestrians, consistent
// with one another, and whose table shows them; and a short run of the filtered executor, which
// says so in its table and JSON and reports what the safety filter did.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

using nlohmann::json;

TEST(BenchLoopBreaches, ReportedPerKindBesideTheCollisionsAndTheSmallestDistances) {
  ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  const CliRun run = run_cli(
      LF_BENCH_LOOP_BINARY,
      {"--n", "16", "--rate-hz", "10", "--cycles", "150", "--pedestrians", "4", "--mode", "full",
       "--out-json", (dir / "loop.json").string(), "--out-md", (dir / "loop.md").string()},
      dir, 240);
  ASSERT_NE(run.exit_code, 1) << run.err;  // 0, or 3 for a missed target: both report
  ASSERT_NE(run.exit_code, 2) << run.err;
  const json document = json::parse(read_file(dir / "loop.json"));
  ASSERT_EQ(document["runs"].size(), 1u);
  const json& summary = document["runs"][0]["summary"];
  const json& breaches = summary["envelope_breaches"];
  const json& collisions = summary["collisions"];
  const double r = 0.2;  // the generated arenas' agent radius
  for (const char* kind : {"robot_robot", "robot_obstacle", "robot_pedestrian"}) {
    ASSERT_TRUE(breaches[kind].is_number_integer()) << kind << " " << summary.dump();
    // A collision is counted per move or tick, a breach per entry: no entry, no collision.
    if (collisions[kind].get<int>() > 0) {
      EXPECT_GT(breaches[kind].get<int>(), 0) << kind;
    }
  }
  EXPECT_EQ(breaches["robot_robot"].get<int>() > 0, summary["min_robot_distance_m"] < 2 * r)
      << summary.dump();
  ASSERT_TRUE(summary["min_obstacle_clearance_m"].is_number()) << summary.dump();
  EXPECT_EQ(breaches["robot_obstacle"].get<int>() > 0, summary["min_obstacle_clearance_m"] < r)
      << summary.dump();
  EXPECT_EQ(breaches["robot_pedestrian"].get<int>() > 0, summary["min_pedestrian_clearance_m"] < r)
      << summary.dump();
  // The contacts with people are the robot-pedestrian breaches, some of them the robots' fault.
  const json& contacts = summary["pedestrian_contacts"];
  ASSERT_TRUE(contacts["contacts"].is_number_integer()) << summary.dump();
  ASSERT_TRUE(contacts["at_fault"].is_number_integer()) << summary.dump();
  EXPECT_EQ(contacts["contacts"], breaches["robot_pedestrian"]);
  EXPECT_GE(contacts["at_fault"].get<int>(), 0);
  EXPECT_LE(contacts["at_fault"].get<int>(), contacts["contacts"].get<int>());
  EXPECT_NE(
      read_file(dir / "loop.md").find("| breaches r-r / r-obst / r-ped | contacts | at fault |"),
      std::string::npos);
  EXPECT_NE(read_file(dir / "loop.md").find("min obst clearance m"), std::string::npos);
}

// The filtered executor's run reports itself as such, the filter's activity beside the ground
// truth, and the contacts judged by the robots' own velocities.
TEST(BenchLoopBreaches, FilteredExecutorRunIsLabelledAndReportsTheFilter) {
  ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  const CliRun run = run_cli(LF_BENCH_LOOP_BINARY,
                             {"--n", "8", "--rate-hz", "10", "--cycles", "60", "--pedestrians", "2",
                              "--executor", "filtered", "--out-json", (dir / "loop.json").string(),
                              "--out-md", (dir / "loop.md").string()},
                             dir, 240);
  ASSERT_NE(run.exit_code, 1) << run.err;
  ASSERT_NE(run.exit_code, 2) << run.err;
  const json document = json::parse(read_file(dir / "loop.json"));
  ASSERT_EQ(document["runs"].size(), 1u);
  const json& config = document["runs"][0]["config"];
  const json& summary = document["runs"][0]["summary"];
  EXPECT_EQ(config["executor"], "filtered");
  EXPECT_EQ(summary["executor"], "filtered");
  ASSERT_TRUE(summary.contains("safety_filter")) << summary.dump();
  // 8 robots, 60 ticks of 10 sub-steps.
  EXPECT_EQ(summary["safety_filter"]["robot_substeps"], 8 * 60 * 10);
  EXPECT_LE(summary["pedestrian_contacts"]["at_fault"].get<int>(),
            summary["pedestrian_contacts"]["contacts"].get<int>());
  const std::string markdown = read_file(dir / "loop.md");
  EXPECT_NE(markdown.find("## Safety filter (filtered executor)"), std::string::npos);
  EXPECT_NE(markdown.find("| full | filtered | 8 |"), std::string::npos);
  EXPECT_NE(markdown.find("filtered executor: double integrators"), std::string::npos);
}

TEST(BenchLoopBreaches, UnknownExecutorIsAUsageError) {
  ScratchDir scratch;
  const CliRun run = run_cli(LF_BENCH_LOOP_BINARY, {"--executor", "teleport"}, scratch.path(), 60);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--executor"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace lf::test
