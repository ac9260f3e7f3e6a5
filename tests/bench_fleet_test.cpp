// lf-bench-fleet, the whole loop under load: a short real run (4 multirotors, a pedestrian,
// lf-missiond's lifelong goals) whose processes stop cleanly, whose goals are reached, and whose
// report's counts agree with the recording (the database history, read here with plain SQL, and
// lf-sim's summary and recording); a stop by SIGTERM of a run with lf-sim's faults, which reach
// lf-sim; and bad flags. Domain 217/218, ports 17297/17298.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/sqlite_count.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

class BenchFleet : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(dir_ / "fleet.json") << kFourCornerFleet; }
  std::vector<std::string> run_flags(const std::string& out, int domain, int port) const {
    return {"--fleet", (dir_ / "fleet.json").string(), "--domain", std::to_string(domain),
            "--port",  std::to_string(port),           "--out",    (dir_ / out).string()};
  }
  static json read_json(const fs::path& file) {
    std::ifstream stream(file);
    return json::parse(stream, nullptr, false);
  }
  // No process the report names is alive (a reused pid would run another program).
  static void expect_no_survivor(const json& report) {
    ASSERT_TRUE(report["processes"].is_array());
    for (const json& process : report["processes"]) {
      const fs::path proc = fs::path("/proc") / std::to_string(process["pid"].get<int>());
      const std::string cmdline = read_file(proc / "cmdline");
      EXPECT_EQ(cmdline.find(process["name"].get<std::string>()), std::string::npos)
          << process["name"] << " (pid " << process["pid"] << ") survived";
    }
  }

  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

double number(const json& report, const std::string& path) {
  const json::json_pointer pointer(path);
  EXPECT_TRUE(report.contains(pointer) && report.at(pointer).is_number()) << path;
  return report.contains(pointer) && report.at(pointer).is_number()
             ? report.at(pointer).get<double>()
             : -1;
}

// The closest two robot centres at any sample of lf-sim's recording (its ground truth at 10 Hz).
double closest_recorded_pair(const json& recording) {
  std::vector<std::vector<Eigen::Vector3d>> paths;
  for (const json& robot : recording["paths"]) {
    paths.emplace_back();
    for (const json& point : robot["path"])
      paths.back().emplace_back(point[0].get<double>(), point[1].get<double>(),
                                point[2].get<double>());
  }
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < paths.size(); ++a)
    for (std::size_t b = a + 1; b < paths.size(); ++b)
      for (std::size_t t = 0; t < std::min(paths[a].size(), paths[b].size()); ++t)
        closest = std::min(closest, (paths[a][t] - paths[b][t]).norm());
  return closest;
}

// The report's goals and replans are the database's over its window, and every replan of the
// server's counter is a plan row (up to the few between a get_state and the window's edges).
void expect_counts_agree_with_database(const json& report, const fs::path& db) {
  const std::vector<std::int64_t> window = {report["window_ms"][0].get<std::int64_t>(),
                                            report["window_ms"][1].get<std::int64_t>()};
  const long long reached = sqlite_count(db,
                                         "SELECT COUNT(*) FROM goal_transitions WHERE to_state = "
                                         "'reached' AND time_ms >= ?1 AND time_ms < ?2",
                                         window);
  const long long plans =
      sqlite_count(db, "SELECT COUNT(*) FROM plans WHERE time_ms >= ?1 AND time_ms < ?2", window);
  EXPECT_GT(reached, 0);
  EXPECT_EQ(number(report, "/goals/reached"), reached);
  EXPECT_EQ(number(report, "/replan_time/plans"), plans);
  EXPECT_NEAR(number(report, "/planner/replans"), plans, 5);
}

// The report's ground truth is lf-sim's: its summary, and the recording it wrote beside it.
void expect_safety_agrees_with_sim(const json& report, const json& sim, const json& recording) {
  const json& safety = report["safety"];
  EXPECT_EQ(safety["collision_events"], sim["collision_events"]);
  EXPECT_EQ(safety["collisions_by_kind"], sim["collisions"]["summary"]);
  EXPECT_EQ(safety["envelope_breaches"], sim["envelope_breaches"]);
  EXPECT_EQ(safety["pedestrian_contacts"], sim["pedestrian_contacts"]);
  EXPECT_NEAR(number(report, "/safety/min_robot_distance_m"),
              sim["min_robot_distance_m"].get<double>(), 1e-3);
  ASSERT_TRUE(recording["collisions"]["events"].is_array()) << recording["collisions"].dump();
  EXPECT_EQ(static_cast<double>(recording["collisions"]["events"].size()),
            number(report, "/safety/collision_events"));
  EXPECT_EQ(recording["collisions"]["summary"], sim["collisions"]["summary"]);
  // lf-sim's monitor watches every physics step; its 10 Hz samples cannot come closer.
  EXPECT_GE(closest_recorded_pair(recording),
            number(report, "/safety/min_robot_distance_m") - 1e-3);
}

TEST_F(BenchFleet, ShortRunReportsTheLoopAndLeavesNothingBehind) {
  std::vector<std::string> flags = run_flags("run", 217, 17297);
  flags.insert(flags.end(), {"--duration-s", "15", "--pedestrians", "1", "--rate-hz", "10"});
  const CliRun run = run_cli(LF_BENCH_FLEET_BINARY, flags, dir_, 120);
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const json report = read_json(dir_ / "run" / "report.json");
  ASSERT_TRUE(report.is_object()) << run.err;
  EXPECT_EQ(report["completed"], true);
  EXPECT_EQ(report["stopped_by"], "duration");
  EXPECT_GE(number(report, "/measured_s"), 15);
  EXPECT_EQ(report["config"]["goal_source"], "lf-missiond");
  EXPECT_EQ(report["config"]["robots"], 4);

  EXPECT_GT(number(report, "/goals/reached"), 0) << "no goal reached in 15 s";
  EXPECT_GT(number(report, "/goals/per_minute"), 0);
  // At 10 Hz for 15 s: about 150 replans (fewer on a loaded machine), each with its solve time
  // in the database.
  EXPECT_GT(number(report, "/planner/replans"), 50);
  EXPECT_GT(number(report, "/planner/achieved_hz"), 3);
  EXPECT_GE(number(report, "/planner/deadline_misses"), 0);
  EXPECT_GE(number(report, "/planner/deadline_miss_percent"), 0);
  EXPECT_GT(number(report, "/replan_time/plans"), 50);
  EXPECT_GT(number(report, "/replan_time/p50_ms"), 0);
  EXPECT_GE(number(report, "/replan_time/p99_ms"), number(report, "/replan_time/p50_ms"));
  // Ground truth from lf-sim: collisions are counted (zero or not), the distance measured.
  EXPECT_GE(number(report, "/safety/collision_events"), 0);
  EXPECT_GT(number(report, "/safety/min_robot_distance_m"), 0);
  // Beside the collisions, the envelope breaches (at least one per collision of the kind) and the
  // smallest gaps; the cylinder and the person are there, so both gaps are measured.
  for (const char* kind : {"robot_robot", "robot_obstacle", "robot_pedestrian"})
    EXPECT_GE(number(report, std::string("/safety/envelope_breaches/") + kind), 0) << kind;
  EXPECT_GE(number(report, "/safety/envelope_breaches/robot_pedestrian"),
            number(report, "/safety/collisions_by_kind/robot_moving_collisions"));
  // The contacts with people are those breaches, some of them the robots' fault.
  const double contacts = number(report, "/safety/pedestrian_contacts/contacts");
  const double at_fault = number(report, "/safety/pedestrian_contacts/at_fault");
  EXPECT_EQ(contacts, number(report, "/safety/envelope_breaches/robot_pedestrian"));
  EXPECT_GE(at_fault, 0);
  EXPECT_LE(at_fault, contacts);
  if (number(report, "/safety/collisions_by_kind/robot_moving_collisions") > 0) {
    EXPECT_GT(contacts, 0);
  }
  EXPECT_TRUE(report["safety"]["min_obstacle_clearance_m"].is_number());
  EXPECT_TRUE(report["safety"]["min_pedestrian_gap_m"].is_number());
  EXPECT_GE(number(report, "/tracking/p95_m"), number(report, "/tracking/p50_m"));
  EXPECT_TRUE(report["targets"]["no_robot_or_static_collision"].is_boolean());
  EXPECT_TRUE(report["targets"]["no_contact_at_fault"].is_boolean());
  EXPECT_TRUE(report["targets"]["replans_on_time_99_percent"].is_boolean());
  EXPECT_GE(number(report, "/pedestrians/seen_on_server_max"), 1) << "lf-sim reported no person";

  // Every process sampled about once a second; the server plans, so it uses CPU.
  ASSERT_EQ(report["processes"].size(), 4u);
  std::vector<std::string> names;
  for (const json& process : report["processes"]) {
    names.push_back(process["name"]);
    EXPECT_EQ(process["exit_code"], 0) << process["name"] << ": see " << process["log"];
    EXPECT_EQ(process["killed"], false) << process["name"];
    EXPECT_GE(process.value("cpu_samples", 0), 10) << process["name"];
    EXPECT_GT(process.value("rss_max_mb", 0.0), 1.0) << process["name"];
    EXPECT_GE(process.value("cpu_max_percent", -1.0), process.value("cpu_mean_percent", 0.0));
    if (process["name"] == "lf-server") {
      EXPECT_GT(process.value("cpu_mean_percent", 0.0), 5.0);
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"lf-server", "lf-agent", "lf-sim", "lf-missiond"}));
  expect_no_survivor(report);

  for (const char* file : {"report.md", "plot.svg", "recording.json", "missions.db"})
    EXPECT_TRUE(fs::exists(dir_ / "run" / file)) << file;
  const std::string markdown = read_file(dir_ / "run" / "report.md");
  EXPECT_NE(markdown.find("| run | robots |"), std::string::npos);
  EXPECT_NE(
      markdown.find(
          "| breaches r-r / r-obst / r-ped | contacts | at fault | min gap r-obst / r-ped m |"),
      std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("lf-missiond"), std::string::npos);
  EXPECT_NE(read_file(dir_ / "run" / "plot.svg").find("</svg>"), std::string::npos);
  EXPECT_NE(run.out.find("history goals --db"), std::string::npos) << run.out;

  expect_counts_agree_with_database(report, dir_ / "run" / "missions.db");
  const json recording = read_json(dir_ / "run" / "recording.json");
  ASSERT_TRUE(recording.contains("paths"));
  EXPECT_EQ(recording["paths"].size(), 4u);
  expect_safety_agrees_with_sim(report, read_json(dir_ / "run" / "sim-summary.json"), recording);
}

TEST_F(BenchFleet, SigtermStopsTheRunCleanlyWithAReport) {
  std::vector<std::string> arguments = {LF_BENCH_FLEET_BINARY};
  for (const std::string& flag : run_flags("stopped", 218, 17298)) arguments.push_back(flag);
  // The faults lf-sim is to inject, to see that they reach it (an outage that never comes).
  arguments.insert(arguments.end(),
                   {"--duration-s", "0", "--pedestrians", "0", "--pose-latency-ms", "12",
                    "--pose-loss", "0.25", "--lose-tracking", "cf03:1000:1001"});
  ChildProcess bench(arguments, dir_ / "bench.log");
  ASSERT_TRUE(bench.started());
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (bench.log().find("measuring") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline && !bench.wait_exit(100ms))
    std::this_thread::sleep_for(100ms);
  ASSERT_NE(bench.log().find("measuring until Ctrl-C"), std::string::npos) << bench.log();
  std::this_thread::sleep_for(3s);
  EXPECT_EQ(bench.stop(), 0) << bench.log();  // SIGTERM, like Ctrl-C
  const json report = read_json(dir_ / "stopped" / "report.json");
  ASSERT_TRUE(report.is_object()) << bench.log();
  EXPECT_EQ(report["stopped_by"], "signal");
  EXPECT_EQ(report["completed"], true);
  EXPECT_GT(number(report, "/planner/replans"), 10);
  expect_no_survivor(report);

  const json& faults = report["config"]["sim_faults"];
  EXPECT_EQ(faults["pose_latency_ms"], 12) << faults.dump();
  EXPECT_EQ(faults["pose_loss"], 0.25) << faults.dump();
  EXPECT_EQ(faults["lose_tracking"][0]["robot"], "cf03") << faults.dump();
  EXPECT_TRUE(faults["pedestrian_speed_mps"].is_null()) << faults.dump();
  EXPECT_GE(number(report, "/sim_started_before_window_s"), 0);
  // lf-sim ran them: its own settings, and about a quarter of its poses dropped.
  EXPECT_EQ(report["motion_capture"]["latency_ms"], 12) << report["motion_capture"].dump();
  EXPECT_EQ(report["motion_capture"]["pose_loss"], 0.25) << report["motion_capture"].dump();
  const double published = number(report, "/motion_capture/poses_published");
  const double dropped = number(report, "/motion_capture/poses_dropped");
  EXPECT_GT(published + dropped, 4 * 100) << "four robots for more than a second at 100 Hz";
  EXPECT_NEAR(dropped / (published + dropped), 0.25, 0.1);
  EXPECT_NE(read_file(dir_ / "stopped" / "report.md")
                .find("pose latency 12 ms, cf03 lost 1000-1001 s, 25 % poses lost"),
            std::string::npos);
}

TEST_F(BenchFleet, BadFlagsExitTwoNamingTheFlag) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--mode", "fast"}, "--mode"},
      {{"--robots", "0"}, "--robots"},
      {{"--rate-hz", "0"}, "--rate-hz"},
      {{"--duration-s", "-1"}, "--duration-s"},
      {{"--fleet", (dir_ / "missing.json").string()}, "--fleet"},
      {{"--fleet", (dir_ / "fleet.json").string(), "--robots", "4"}, "--robots"},
      {{"--port", "70000"}, "--port"},
      {{"--live", "--quiet"}, "--live"},
      {{"--combine", "nodir"}, "--combine"},
      {{"--pedestrian-speed", "fast"}, "--pedestrian-speed"},
      {{"--pedestrian-speed", "11"}, "--pedestrian-speed"},
      {{"--pedestrians", "0", "--pedestrian-speed", "1"}, "--pedestrian-speed"},
      {{"--pose-latency-ms", "-5"}, "--pose-latency-ms"},
      {{"--pose-loss", "1"}, "--pose-loss"},
      {{"--pose-loss", "-0.5"}, "--pose-loss"},
      {{"--lose-tracking", "cf01"}, "--lose-tracking"},
      {{"--lose-tracking", "cf01:soon"}, "--lose-tracking"},
      {{"--lose-tracking", "cf01:5:2"}, "--lose-tracking"},
      {{"--lose-tracking", "cf01:1:2:3"}, "--lose-tracking"},
      // Only the fleet knows its robots: arena16 has no cf99.
      {{"--lose-tracking", "cf99:1:2", "--out", (dir_ / "unused").string()}, "cf99"},
      {{"--frobnicate"}, "--frobnicate"}};
  for (const auto& [flags, named] : cases) {
    const CliRun run = run_cli(LF_BENCH_FLEET_BINARY, flags, dir_, 30);
    EXPECT_EQ(run.exit_code, 2) << flags.front() << ": " << run.err;
    EXPECT_NE(run.first_error_line.find(named), std::string::npos)
        << flags.front() << ": " << run.first_error_line;
  }
  const CliRun help = run_cli(LF_BENCH_FLEET_BINARY, {"--help"}, dir_, 30);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: lf-bench-fleet"), std::string::npos);
}

}  // namespace
}  // namespace lf::test
