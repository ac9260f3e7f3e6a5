// Target following end to end, as in the LF paper's ground-robot demonstration: lf-bench-fleet
// runs the real lf-server, lf-agent, lf-sim and lf-missiond --mode follow with the four ground
// robots of examples/follow4.json round the target lf-sim moves on a figure-eight
// (examples/follow4_target.json) and reports to the server as a moving obstacle. After the
// settling time every follower holds its slot within the tolerance, and nothing collides or
// touches the target. Domain 213, port 17313.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The tolerance of "reach and hold their slots", after settling: each follower's median distance
// from its slot, and the 95th percentile over every follower and sample (the formation brushes
// the two poles, whose slots are skipped while blocked). The target moves 0.3 m/s and the slots
// are re-sent every 0.25 m; bench/README.md, "Target following", has the measured numbers, and
// why the server predicts the target only 1 s ahead and lets a new plan take over 0.2 s after
// its deadline (as for multirotors).
constexpr double kMedianToleranceM = 0.3;
constexpr double kP95ToleranceM = 0.6;

json read_json(const fs::path& file) {
  std::ifstream stream(file);
  return json::parse(stream, nullptr, false);
}

double number(const json& document, const std::string& path) {
  const json::json_pointer pointer(path);
  EXPECT_TRUE(document.contains(pointer) && document.at(pointer).is_number()) << path;
  return document.contains(pointer) && document.at(pointer).is_number()
             ? document.at(pointer).get<double>()
             : -1;
}

TEST(BenchFollow, FourGroundRobotsReachAndHoldTheirSlotsRoundAMovingTarget) {
  ScratchDir scratch;
  const fs::path examples = fs::path(LF_SOURCE_DIR) / "examples";
  const fs::path out = scratch.path() / "follow";
  const CliRun run = run_cli(LF_BENCH_FLEET_BINARY,
                             {"--fleet",
                              (examples / "follow4.json").string(),
                              "--pedestrians",
                              "0",
                              "--pedestrian-file",
                              (examples / "follow4_target.json").string(),
                              "--mode",
                              "follow",
                              "--target",
                              "leader",
                              "--follow-settle-s",
                              "12",
                              "--duration-s",
                              "35",
                              "--domain",
                              "213",
                              "--port",
                              "17313",
                              "--out",
                              out.string(),
                              "--quiet"},
                             scratch.path(), 150);
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const json report = read_json(out / "report.json");
  ASSERT_TRUE(report.is_object()) << run.err;
  EXPECT_EQ(report["completed"], true);
  EXPECT_EQ(report["config"]["mode"], "follow");
  EXPECT_EQ(report["missiond"]["settings"]["target"], "leader");
  // The slots were re-sent as the target moved (each re-send supersedes a robot's goal).
  EXPECT_GT(number(report, "/missiond/counts/superseded"), 8);
  EXPECT_GE(number(report, "/pedestrians/seen_on_server_max"), 1) << "the target was not reported";

  const json& follow = report["follow"];
  ASSERT_TRUE(follow.is_object()) << report.dump(2);
  ASSERT_EQ(follow["error"], "") << follow.dump(2);
  EXPECT_DOUBLE_EQ(follow["radius_m"].get<double>(), 1.0);  // lf-missiond's default
  EXPECT_GT(number(follow, "/samples"), 150);               // 10 Hz for about 20 s
  EXPECT_LE(number(follow, "/slot_error_m/p95"), kP95ToleranceM) << follow.dump(2);
  ASSERT_EQ(follow["robots"].size(), 4u);
  for (const json& robot : follow["robots"])
    EXPECT_LE(robot["p50"].get<double>(), kMedianToleranceM) << robot.dump();
  EXPECT_LE(number(follow, "/radius_error_m/p95"), kP95ToleranceM);
  // Kept clear of the target (a body, surface to surface), of each other and of the poles.
  EXPECT_GT(number(follow, "/min_target_gap_m"), 0) << follow.dump(2);
  EXPECT_EQ(number(report, "/safety/collision_events"), 0) << report["safety"].dump(2);
  EXPECT_GT(number(report, "/safety/min_obstacle_clearance_m"), 0);
  EXPECT_EQ(number(report, "/safety/pedestrian_contacts/contacts"), 0);

  std::ifstream markdown_file(out / "report.md");
  const std::string markdown((std::istreambuf_iterator<char>(markdown_file)), {});
  EXPECT_NE(markdown.find("| slot error p50 / p95 / max cm |"), std::string::npos) << markdown;
}

}  // namespace
}  // namespace lf::test
