// End to end: the real lf-missiond against the real lf-server, with lf-sim and lf-agent flying
// four multirotors in real time. Asynchronous missions reach goals and survive the server killed
// with SIGKILL and restarted, the summary matching what the server recorded; synchronous missions
// give the team its goals in rounds; bad flags exit 2, a server that is gone exits 3.
// Domains 212 and 222, ports 17292 and 17392.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "clients/line_client.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

json read_json(const fs::path& file) {
  return json::parse(read_file(file), nullptr, false);
}

class MissiondTest : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(path("fleet.json")) << square_fleet().dump(2); }
  fs::path path(const std::string& name) const { return dir_ / name; }
  std::string server_address() const {
    return std::string("127.0.0.1:").append(std::to_string(port_));
  }

  std::unique_ptr<ChildProcess> start_server(const std::string& log) {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{LF_SERVER_BINARY, "--fleet", path("fleet.json").string(),
                                 "--listen", server_address(), "--db", path("missions.db").string(),
                                 "--domain", std::to_string(domain_), "--rate-hz", "10"},
        path(log));
  }
  // The server, then the agents and the simulator of the fleet.
  void start_fleet(int domain, int port) {
    domain_ = domain;
    port_ = port;
    server_ = start_server("lf-server-1.log");
    agent_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{LF_AGENT_BINARY, "--fleet", path("fleet.json").string(),
                                 "--domain", std::to_string(domain)},
        path("lf-agent.log"));
    sim_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{LF_SIM_BINARY, path("fleet.json").string(), "--domain",
                                 std::to_string(domain), "--duration-s", "120", "--quiet"},
        path("lf-sim.log"));
    ASSERT_TRUE(server_->started() && agent_->started() && sim_->started());
    ASSERT_NO_FATAL_FAILURE(expect_listening());
  }
  // A server that cannot listen (the port taken) exits at once: fail here, not later.
  void expect_listening() {
    clients::LineClient probe("127.0.0.1", static_cast<unsigned short>(port_), 10s);
    ASSERT_TRUE(probe.connected()) << server_->log();
    ASSERT_FALSE(server_->wait_exit(200ms)) << server_->log();
  }
  std::unique_ptr<ChildProcess> start_missiond(std::vector<std::string> flags,
                                               const std::string& log) {
    std::vector<std::string> arguments{LF_MISSIOND_BINARY, "--server", server_address(), "--fleet",
                                       path("fleet.json").string()};
    arguments.insert(arguments.end(), flags.begin(), flags.end());
    return std::make_unique<ChildProcess>(arguments, path(log));
  }
  std::string logs() const {
    return std::string("--- lf-server:\n")
        .append(server_ ? server_->log() : "")
        .append("\n--- lf-agent:\n")
        .append(agent_ ? agent_->log() : "");
  }

  ScratchDir scratch_;  // first: removed after the processes that write into it
  const fs::path dir_ = scratch_.path();
  int domain_ = 0;
  int port_ = 0;
  std::unique_ptr<ChildProcess> server_, agent_, sim_;
};

// The reached goals of the server's history, by goal id.
std::set<std::int64_t> reached_in_history(int port) {
  clients::LineClient client("127.0.0.1", static_cast<unsigned short>(port), 5s);
  const json page = client.request({{"type", "get_history"}, {"kind", "goals"}, {"limit", 1000}});
  std::set<std::int64_t> reached;
  for (const auto& goal : page["result"]["items"])
    if (goal["state"] == "reached") reached.insert(goal["goal_id"].get<std::int64_t>());
  return reached;
}

TEST_F(MissiondTest, AsyncMissionReachesGoalsAndSurvivesAServerRestart) {
  ASSERT_NO_FATAL_FAILURE(start_fleet(212, 17292));
  const auto started = Clock::now();
  auto missiond = start_missiond({"--duration-s", "20", "--report-every-s", "2", "--seed", "5",
                                  "--summary-out", path("summary.json").string()},
                                 "lf-missiond.log");
  ASSERT_TRUE(missiond->started());

  std::this_thread::sleep_for(9s);
  server_->kill_now();
  const double killed_at = seconds_since(started);
  std::this_thread::sleep_for(1s);
  server_ = start_server("lf-server-2.log");
  ASSERT_TRUE(server_->started());
  ASSERT_NO_FATAL_FAILURE(expect_listening());
  // A robot that arrived while the server was down gets its next goal once missiond is back.
  const double outage_s = seconds_since(started) - killed_at;

  ASSERT_EQ(missiond->wait_exit(25s), 0) << missiond->log() << logs();
  const std::string output = missiond->log();
  EXPECT_NE(output.find("async mission started with 4 robots"), std::string::npos) << output;
  EXPECT_NE(output.find("s: reached "), std::string::npos) << output;
  EXPECT_NE(output.find("lf-server connection lost, reconnecting"), std::string::npos) << output;
  EXPECT_NE(output.find("lf-server is back"), std::string::npos) << output;
  EXPECT_NE(output.find("lf-missiond summary (async, 4 robots, ended by duration)"),
            std::string::npos)
      << output;

  const json summary = read_json(path("summary.json"));
  ASSERT_TRUE(summary.is_object()) << output;
  const json& counts = summary["counts"];
  EXPECT_EQ(summary["ended_by"], "duration");
  EXPECT_GE(counts["reached"].get<int>(), 6) << summary.dump(2);
  EXPECT_EQ(summary["goals"].size(), counts["reached"].get<std::size_t>());
  EXPECT_GE(counts["sent"].get<int>(), counts["reached"].get<int>());
  EXPECT_GE(summary["reconnections"].get<int>(), 1) << output;
  EXPECT_GT(summary["goals_per_minute"].get<double>(), 0);
  EXPECT_EQ(summary["waits_s"]["count"], counts["reached"]);

  // Goals were reached on both sides of the restart; each record is plausible and, but for
  // the few that SIGKILL may have cost the history, recorded as reached by the server.
  double last_reached = 0;
  std::set<std::string> robots;
  for (const auto& goal : summary["goals"]) {
    EXPECT_GT(goal["distance_m"].get<double>(), 0) << goal.dump();
    EXPECT_GT(goal["duration_s"].get<double>(), 0) << goal.dump();
    // Async: the next goal at once, but for the restart's outage.
    EXPECT_LT(goal["waited_s"].get<double>(), 1.5 + outage_s) << goal.dump();
    last_reached = std::max(last_reached, goal["reached_s"].get<double>());
    robots.insert(goal["robot"].get<std::string>());
  }
  EXPECT_GT(last_reached, killed_at + 2) << summary.dump(2);
  EXPECT_EQ(robots.size(), 4u);
  const std::set<std::int64_t> history = reached_in_history(port_);
  int recorded = 0;
  for (const auto& goal : summary["goals"])
    recorded += history.contains(goal["goal_id"].get<std::int64_t>());
  EXPECT_GE(recorded, counts["reached"].get<int>() - 2) << summary.dump(2);
}

TEST_F(MissiondTest, SyncMissionGivesTheTeamGoalsInRoundsAndExitsThreeWhenTheServerIsGone) {
  ASSERT_NO_FATAL_FAILURE(start_fleet(222, 17392));
  const auto run = run_cli(LF_MISSIOND_BINARY,
                           {"--server", server_address(), "--fleet", path("fleet.json").string(),
                            "--mode", "sync", "--goals", "8", "--duration-s", "30", "--quiet",
                            "--seed", "2", "--summary-out", path("summary.json").string()},
                           dir_, 40);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err << logs();
  EXPECT_EQ(run.out.find("s: reached "), std::string::npos) << run.out;  // --quiet
  EXPECT_NE(run.out.find("lf-missiond summary (sync, 4 robots, ended by goals)"), std::string::npos)
      << run.out;
  const json summary = read_json(path("summary.json"));
  ASSERT_TRUE(summary.is_object()) << run.out;
  EXPECT_EQ(summary["ended_by"], "goals");
  EXPECT_GE(summary["counts"]["reached"].get<int>(), 8);
  EXPECT_GE(summary["rounds"].get<int>(), 2);

  // Rounds: four goals assigned at the same moment, the next round only after all four were
  // reached, so the robots that arrived first waited.
  std::map<double, std::vector<json>> by_assignment;
  for (const auto& goal : summary["goals"])
    by_assignment[goal["assigned_s"].get<double>()].push_back(goal);
  std::vector<std::vector<json>> rounds;
  for (const auto& [at, goals] : by_assignment)
    if (goals.size() == 4) rounds.push_back(goals);
  ASSERT_GE(rounds.size(), 2u) << summary.dump(2);
  double first_round_done = 0;
  for (const auto& goal : rounds[0])
    first_round_done = std::max(first_round_done, goal["reached_s"].get<double>());
  double longest_wait = 0;
  for (const auto& goal : rounds[1]) {
    EXPECT_GE(goal["assigned_s"].get<double>(), first_round_done) << summary.dump(2);
    longest_wait = std::max(longest_wait, goal["waited_s"].get<double>());
  }
  EXPECT_GT(longest_wait, 0.2) << summary.dump(2);

  // A server that goes away for longer than the patience ends the daemon with exit 3.
  auto patient = start_missiond({"--patience-s", "2", "--quiet"}, "lf-missiond-patience.log");
  std::this_thread::sleep_for(2s);
  server_->stop();
  EXPECT_EQ(patient->wait_exit(10s), 3) << patient->log();
  EXPECT_NE(patient->log().find("lf-missiond: lf-server at " + server_address() + " gone for"),
            std::string::npos)
      << patient->log();
  // And one that never came: exit 3 once the patience is over.
  const auto never = run_cli(
      LF_MISSIOND_BINARY,
      {"--server", server_address(), "--fleet", path("fleet.json").string(), "--patience-s", "1"},
      dir_, 20);
  EXPECT_EQ(never.exit_code, 3) << never.err;
  EXPECT_NE(never.err.find("cannot reach lf-server"), std::string::npos) << never.err;
}

TEST_F(MissiondTest, BadFlagsExitTwoNamingTheFlag) {
  const std::string fleet = path("fleet.json").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--mode", "fast"}, "--mode:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--robots", "cf01,cf09"}, "--robots:"},
      {{"--server", "127.0.0.1:17292"}, "--fleet:"},
      {{"--fleet", fleet}, "--server:"},
      {{"--server", "localhost", "--fleet", fleet}, "--server:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--region", "0,0,0,1,1"}, "--region:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--region", "5,5,0,9,9,2"}, "--region:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--seed", "-1"}, "--seed:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--goals", "0"}, "--goals:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--duration-s", "x"}, "--duration-s:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--mode", "follow", "--follow-radius",
        "0.1"},
       "--follow-radius:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--target", "leader"}, "--target:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--mode", "follow", "--target-lead-s",
        "-1"},
       "--target-lead-s:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--goal-disc", "3,3,1"}, "--goal-disc:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--goal-disc", "3,3,1,0"}, "--goal-disc:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--goal-disc", "3,3,1,9"}, "--goal-disc:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--goal-disc", "2,2,1,1", "--region",
        "0,0,0,4,4,2"},
       "--goal-disc:"},
      {{"--server", "127.0.0.1:17292", "--fleet", fleet, "--colour", "red"},
       "unknown flag '--colour'"},
  };
  for (const auto& [flags, named] : cases) {
    const CliRun run = run_cli(LF_MISSIOND_BINARY, flags, dir_, 10);
    EXPECT_EQ(run.exit_code, 2) << named << ": " << run.err;
    EXPECT_EQ(run.first_error_line.rfind("lf-missiond: " + named, 0), 0u)
        << named << ": " << run.first_error_line;
  }
  const CliRun help = run_cli(LF_MISSIOND_BINARY, {"--help"}, dir_, 10);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: lf-missiond --server HOST:PORT"), std::string::npos);
}

}  // namespace
}  // namespace lf::test
