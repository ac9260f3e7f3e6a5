// lf-sim as the perception system of a real lf-server, in real time on loopback: its scripted
// pedestrians appear in get_state as moving obstacles whose velocities and positions follow the
// script; reports start once the server comes up (lf-sim started first retries, logging once),
// and the obstacles expire by their ttl after lf-sim exits. Bad pedestrian or report flags exit
// 2 naming the flag and field. Domain 214, port 17294.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "clients/line_client.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kDomain = 214;
constexpr int kPort = 17294;
constexpr const char* kAllocatorToken = "a11ocat0r-t0ken-0001";
constexpr const char* kViewerToken = "v1ewer-t0ken-00000001";

// One multirotor hovering in a corner (no agent: it holds hover thrust where it starts).
json corner_fleet() {
  return {{"workspace", {{"min", {0, 0, 0}}, {"max", {6, 6, 2}}}},
          {"obstacles", json::array()},
          {"agent_radius", 0.2},
          {"target_radius", 0.1},
          {"travel_distance", 0.2},
          {"agents", {{{"id", "cf01"}, {"start", {0.5, 0.5, 1.0}}, {"goal", {0.5, 0.5, 1.0}}}}}};
}

// alice walks +x along y = 1 at 0.5 m/s; bob, a sphere, drifts along y = 5 and up at 0.6 m/s.
// Neither reaches its turn within the run (8 s and 6.7 s).
json pedestrians() {
  return json::parse(R"({"pedestrians": [
    {"id": "alice", "shape": "cylinder", "radius": 0.25, "z": [0, 1.8],
     "waypoints": [[1, 1, 0], [5, 1, 0]], "speed": 0.5},
    {"id": "bob", "shape": "sphere", "radius": 0.3,
     "waypoints": [[1, 5, 1], [5, 5, 1.5]], "speed": 0.6}]})");
}

std::int64_t unix_ms_now() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Eigen::Vector3d vector_of(const json& value) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < value.size() && i < 3; ++i) v[static_cast<int>(i)] = value[i];
  return v;
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

class ObstacleReports : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(path("fleet.json")) << corner_fleet().dump(2);
    std::ofstream(path("pedestrians.json")) << pedestrians().dump(2);
    std::ofstream(path("tokens.json"))
        << json({{"tokens",
                  {{{"name", "lf-sim"}, {"token", kAllocatorToken}, {"role", "allocator"}},
                   {{"name", "test"}, {"token", kViewerToken}, {"role", "viewer"}}}}})
               .dump();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

// The obstacles of a get_state, by id; empty when the reply is not ok.
std::map<std::string, json> obstacles_of(const json& state) {
  std::map<std::string, json> obstacles;
  if (!state.is_object() || state.value("ok", false) != true) return obstacles;
  for (const json& obstacle : state["result"]["obstacles"]) obstacles[obstacle["id"]] = obstacle;
  return obstacles;
}

// When the script started (unix ms), as implied by one obstacle of one get_state: where it is
// at the reply's time_ms (its reported centre moved on at its velocity) along its straight
// first segment. Also checks that it is on that segment and moves as scripted.
double implied_start_ms(const json& obstacle, std::int64_t time_ms) {
  const json& shape = obstacle["shape"];
  const Eigen::Vector3d velocity = vector_of(obstacle["velocity"]);
  const double since_report_s =
      static_cast<double>(time_ms - obstacle["updated_ms"].get<std::int64_t>()) / 1e3;
  EXPECT_EQ(obstacle["expires_ms"].get<std::int64_t>() - obstacle["updated_ms"].get<std::int64_t>(),
            1000)
      << obstacle.dump();
  if (obstacle["id"] == "alice") {
    EXPECT_EQ(shape["type"], "cylinder");
    EXPECT_DOUBLE_EQ(shape["radius"].get<double>(), 0.25);
    EXPECT_EQ(shape["z"], json::array({0.0, 1.8}));
    EXPECT_NEAR((velocity - Eigen::Vector3d(0.5, 0, 0)).norm(), 0, 1e-9) << obstacle.dump();
    const Eigen::Vector3d centre = vector_of(shape["center"]) + velocity * since_report_s;
    EXPECT_NEAR(centre.y(), 1.0, 1e-9) << obstacle.dump();
    return static_cast<double>(time_ms) - 1e3 * (centre.x() - 1) / 0.5;
  }
  const Eigen::Vector3d bob_start(1, 5, 1);
  const Eigen::Vector3d bob_direction = Eigen::Vector3d(4, 0, 0.5).normalized();
  EXPECT_EQ(shape["type"], "sphere");
  EXPECT_DOUBLE_EQ(shape["radius"].get<double>(), 0.3);
  EXPECT_NEAR((velocity - 0.6 * bob_direction).norm(), 0, 1e-9) << obstacle.dump();
  const Eigen::Vector3d offset = vector_of(shape["center"]) + velocity * since_report_s - bob_start;
  EXPECT_NEAR((offset - offset.dot(bob_direction) * bob_direction).norm(), 0, 1e-6)
      << obstacle.dump();  // on the segment's line
  return static_cast<double>(time_ms) - 1e3 * offset.dot(bob_direction) / 0.6;
}

TEST_F(ObstacleReports, PedestriansReachTheServerFollowTheScriptAndExpireAfterTheSim) {
  // lf-sim first: it has no server to talk to for the first 1.5 s.
  const std::int64_t launched_ms = unix_ms_now();
  ChildProcess sim({LF_SIM_BINARY, path("fleet.json"), "--domain", std::to_string(kDomain),
                    "--duration-s", "6", "--pedestrians", path("pedestrians.json"),
                    "--report-obstacles", "127.0.0.1:" + std::to_string(kPort), "--report-token",
                    kAllocatorToken, "--summary-out", path("summary.json")},
                   path("lf-sim.log"));
  ASSERT_TRUE(sim.started());
  std::this_thread::sleep_for(1500ms);
  ChildProcess server({LF_SERVER_BINARY, "--fleet", path("fleet.json"), "--listen",
                       "127.0.0.1:" + std::to_string(kPort), "--db", path("missions.db"),
                       "--domain", std::to_string(kDomain), "--tokens", path("tokens.json")},
                      path("lf-server.log"));
  ASSERT_TRUE(server.started());
  clients::LineClient client("127.0.0.1", kPort, 10s);
  ASSERT_TRUE(client.connected()) << server.log();
  ASSERT_EQ(client.request({{"type", "hello"}, {"protocol", 1}, {"token", kViewerToken}})["ok"],
            true);
  const auto state = [&] { return client.request({{"type", "get_state"}}); };

  const auto appear_by = Clock::now() + 5s;
  while (obstacles_of(state()).size() < 2 && Clock::now() < appear_by)
    std::this_thread::sleep_for(50ms);
  ASSERT_EQ(obstacles_of(state()).size(), 2u) << state().dump() << sim.log();

  // Every sample implies the same script start, shortly after lf-sim was launched.
  std::vector<double> starts;
  for (int sample = 0; sample < 8; ++sample) {
    const json reply = state();
    const std::int64_t time_ms = reply["result"]["time_ms"];
    const auto obstacles = obstacles_of(reply);
    ASSERT_EQ(obstacles.size(), 2u) << reply.dump();
    for (const auto& [id, obstacle] : obstacles)
      starts.push_back(implied_start_ms(obstacle, time_ms));
    std::this_thread::sleep_for(150ms);
  }
  const auto [earliest, latest] = std::minmax_element(starts.begin(), starts.end());
  RecordProperty("script_start_spread_ms", std::to_string(*latest - *earliest));
  RecordProperty("script_start_after_launch_ms", std::to_string(*earliest - launched_ms));
  EXPECT_LT(*latest - *earliest, 100.0) << "the positions drift from the script";
  EXPECT_GE(*earliest, static_cast<double>(launched_ms) - 20);
  EXPECT_LE(*latest, static_cast<double>(launched_ms) + 3000);

  // After lf-sim exits nobody removes them: they are still there, then their ttl runs out.
  ASSERT_EQ(sim.wait_exit(15s), std::optional<int>(0)) << sim.log();
  const auto exited = Clock::now();
  EXPECT_EQ(obstacles_of(state()).size(), 2u) << "gone before their ttl";
  while (!obstacles_of(state()).empty() && Clock::now() < exited + 3s)
    std::this_thread::sleep_for(50ms);
  EXPECT_TRUE(obstacles_of(state()).empty()) << state().dump();
  EXPECT_GT(Clock::now() - exited, 500ms);
  EXPECT_EQ(server.stop(), std::optional<int>(0)) << server.log();

  const json summary = json::parse(read_file(path("summary.json")), nullptr, false);
  ASSERT_TRUE(summary.is_object()) << sim.log();
  const json& reports = summary["obstacle_reports"];
  EXPECT_GE(reports["sent"].get<int>(), 15) << reports.dump();   // about 4 s at 10 Hz
  EXPECT_GE(reports["failed"].get<int>(), 5) << reports.dump();  // the first 1.5 s
  EXPECT_EQ(reports["last_error"], "cannot connect to 127.0.0.1:17294") << reports.dump();
  EXPECT_EQ(reports["target"], "127.0.0.1:17294");
  EXPECT_EQ(reports["ttl_ms"], 1000);
  const std::string log = sim.log();
  EXPECT_EQ(count_of(log, "cannot connect to 127.0.0.1:17294; retrying every second"), 1u) << log;
  EXPECT_EQ(count_of(log, "reporting obstacles to 127.0.0.1:17294"), 1u) << log;
  // alice starts 0.707 m from the hovering robot's axis and walks away: her closest approach is
  // then, surface to surface; bob never comes near.
  ASSERT_EQ(summary["pedestrians"].size(), 2u) << summary.dump();
  const json& alice = summary["pedestrians"][0];
  EXPECT_EQ(alice["id"], "alice");
  EXPECT_NEAR(alice["min_robot_gap_m"].get<double>(), std::sqrt(0.5) - 0.25 - 0.2, 1e-3);
  EXPECT_EQ(alice["closest_robot"], "cf01");
  EXPECT_NEAR(alice["closest_at_s"].get<double>(), 0.0, 1e-3);
  const json& bob = summary["pedestrians"][1];
  EXPECT_NEAR(bob["min_robot_gap_m"].get<double>(), std::sqrt(0.25 + 4.5 * 4.5) - 0.3 - 0.2, 1e-3);
  EXPECT_DOUBLE_EQ(summary["min_pedestrian_gap_m"].get<double>(),
                   alice["min_robot_gap_m"].get<double>());
  EXPECT_TRUE(summary["tracking"].contains("p50_m") && summary["tracking"].contains("p95_m"));
}

struct BadFlags {
  std::vector<std::string> flags;
  std::string error;  // the first stderr line, after "lf-sim: "; "FILE" stands for the bad file
};

TEST_F(ObstacleReports, BadPedestrianFilesAndReportFlagsExitTwoNamingTheField) {
  json bad = pedestrians();
  bad["pedestrians"][1]["speed"] = -1;
  std::ofstream(path("bad.json")) << bad.dump();
  const std::string target = "127.0.0.1:" + std::to_string(kPort);
  const std::vector<BadFlags> cases = {
      {{"--pedestrians", path("bad.json")},
       "--pedestrians FILE: pedestrians[1].speed: expected a number from 0 to 10 m/s, got -1"},
      {{"--report-obstacles", target},
       "--report-obstacles: no pedestrians to report (give --pedestrians FILE or "
       "--random-pedestrians N)"},
      {{"--random-pedestrians", "2", "--report-obstacles", "example.org:80"},
       "--report-obstacles: expected an IPv4 address or localhost as HOST, got 'example.org'"},
      {{"--random-pedestrians", "2", "--report-obstacles", "127.0.0.1"},
       "--report-obstacles: expected HOST:PORT, got '127.0.0.1'"},
      {{"--report-ttl-ms", "500"}, "--report-ttl-ms: only with --report-obstacles"},
      {{"--pedestrian-speed", "1"}, "--pedestrian-speed: only with --random-pedestrians"},
      {{"--pedestrian-accel", "1"}, "--pedestrian-accel: only with --random-pedestrians"},
      {{"--random-pedestrians", "2", "--pedestrian-accel", "25"},
       "--pedestrian-accel: at most 20 m/s^2"},
      {{"--random-pedestrians", "2", "--report-obstacles", target, "--report-rate-hz", "2",
        "--report-ttl-ms", "300"},
       "--report-ttl-ms: 300 ms is shorter than the report period: the obstacles would expire "
       "between reports"},
  };
  for (const BadFlags& bad_case : cases) {
    std::vector<std::string> arguments = {path("fleet.json"), "--domain", std::to_string(kDomain)};
    arguments.insert(arguments.end(), bad_case.flags.begin(), bad_case.flags.end());
    const CliRun run = run_cli(LF_SIM_BINARY, arguments, dir_, 30);
    std::string expected = std::string("lf-sim: ").append(bad_case.error);
    if (const auto file = expected.find("FILE:"); file != std::string::npos) {
      expected.replace(file, 4, path("bad.json"));
    }
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(run.first_error_line, expected);
  }
}

}  // namespace
}  // namespace lf::test
