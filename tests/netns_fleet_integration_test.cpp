// The fleet spread over hosts (issue 29): six network namespaces on one bridge stand in for a LAN.
// lf-server on its host, lf-sim (the motion capture and the robots) on another, four agent hosts
// with four robots each, and lf-missiond with lfctl on a fifth, all on one DDS network file
// (unicast peers, no multicast), except lf-sim, which takes the same network from CYCLONEDDS_URI.
// Where namespaces cannot be made (not root, no iproute2) the tests are skipped with the reason.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/netns_lan.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/sim_summary.hpp"
#include "tests/support/sqlite_count.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Namespaces keep these tests' DDS traffic off loopback, so the id may be any.
constexpr int kDomain = 100;
constexpr int kPort = 7700;
constexpr int kAgentHosts = 4;
constexpr int kRobotsPerHost = 4;
// The hosts that join the DDS domain; the operator's host reaches the server over TCP only.
const std::vector<std::string> kDdsHosts{"server",  "mocap",   "agents1",
                                         "agents2", "agents3", "agents4"};

// arena16's robots are cf01..cf16; agent host k flies cf(4k-3)..cf(4k).
std::string robot_name(int number) {
  return std::string(number < 10 ? "cf0" : "cf") + std::to_string(number);
}

std::string robot_list(int host) {
  std::string ids;
  for (int i = 1; i <= kRobotsPerHost; ++i) {
    if (!ids.empty()) ids += ",";
    ids += robot_name((host - 1) * kRobotsPerHost + i);
  }
  return ids;
}

class FleetAcrossHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const auto why = lan_.unavailable()) GTEST_SKIP() << "skipped: " << *why;
    for (const std::string host :
         {"server", "mocap", "agents1", "agents2", "agents3", "agents4", "operator"}) {
      ASSERT_FALSE(lan_.add_host(host).empty()) << lan_.error();
    }
    nlohmann::json peers = nlohmann::json::array();
    for (const std::string& host : kDdsHosts) peers.push_back(lan_.address(host));
    network_ = {{"interfaces", {"lf0"}}, {"peers", peers}, {"multicast", false}};
    std::ofstream(dir_ / "network.json") << network_.dump(2);
  }

  std::string server_address() const {
    return lan_.address("server") + ":" + std::to_string(kPort);
  }

  // The same network as Cyclone DDS XML, for CYCLONEDDS_URI; with loss_per_mille_, every packet
  // a participant sends is dropped with that chance (Cyclone's test setting: this kernel has no
  // netem).
  std::string network_xml() const {
    std::string xml =
        "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lf0\"/>"
        "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
        "<ParticipantIndex>auto</ParticipantIndex><Peers>";
    for (const auto& peer : network_["peers"])
      xml += "<Peer address=\"" + peer.get<std::string>() + "\"/>";
    xml += "</Peers></Discovery>";
    if (loss_per_mille_ > 0) {
      xml += "<Internal><Test><XmitLossiness>" + std::to_string(loss_per_mille_) +
             "</XmitLossiness></Test></Internal>";
    }
    return xml + "</Domain></CycloneDDS>";
  }

  // `program` on the fleet's DDS network: from the network file, or from CYCLONEDDS_URI (always
  // for lf-sim, so that both ways are used; for every process when packets are lost).
  std::vector<std::string> on_dds(std::vector<std::string> program, bool from_environment) const {
    if (from_environment || loss_per_mille_ > 0) {
      program.insert(program.begin(), {"/usr/bin/env", "CYCLONEDDS_URI=" + network_xml()});
      program.insert(program.end(), {"--domain", std::to_string(kDomain)});
    } else {
      program.insert(program.end(), {"--domain", std::to_string(kDomain), "--dds-network",
                                     (dir_ / "network.json").string()});
    }
    return program;
  }

  std::unique_ptr<ChildProcess> start(const std::string& host, std::vector<std::string> program,
                                      const std::string& log) {
    auto process = std::make_unique<ChildProcess>(lan_.on(host, std::move(program)), dir_ / log);
    EXPECT_TRUE(process->started()) << log;
    return process;
  }

  void start_server() {
    server_ = start("server",
                    on_dds({LF_SERVER_BINARY, "--fleet", fleet_, "--listen", server_address(),
                            "--db", (dir_ / "missions.db").string()},
                           false),
                    "server" + std::to_string(++servers_started_) + ".log");
  }

  void start_fleet() {
    start_server();
    for (int host = 1; host <= kAgentHosts; ++host) {
      // Not quiet: the log says when the agent stops its robots and when the server is back.
      const std::string name = "agents" + std::to_string(host);
      agents_.push_back(start(
          name, on_dds({LF_AGENT_BINARY, "--fleet", fleet_, "--robots", robot_list(host)}, false),
          name + ".log"));
    }
    sim_ = start(
        "mocap",
        on_dds({LF_SIM_BINARY, fleet_, "--summary-out", (dir_ / "sim.json").string(), "--quiet"},
               true),
        "sim.log");
  }

  // lf-missiond on the operator's host: lifelong goals until `goals` are reached or `seconds`.
  std::unique_ptr<ChildProcess> start_missions(int goals, int seconds) {
    return start("operator",
                 {LF_MISSIOND_BINARY, "--server", server_address(), "--fleet", fleet_, "--goals",
                  std::to_string(goals), "--duration-s", std::to_string(seconds), "--patience-s",
                  "60", "--summary-out", (dir_ / "missiond.json").string(), "--quiet"},
                 "missiond.log");
  }

  long long count(const std::string& sql, const std::vector<std::int64_t>& parameters = {}) const {
    return sqlite_count(dir_ / "missions.db", sql, parameters);
  }

  // The fleet is flying: 16 goals reached (at most a minute), before a fault is made.
  void wait_until_flying() const {
    const auto by = std::chrono::steady_clock::now() + 60s;
    while (count("SELECT COUNT(*) FROM goal_transitions WHERE to_state = 'reached'") < 16 &&
           std::chrono::steady_clock::now() < by)
      std::this_thread::sleep_for(200ms);
  }

  // Goals `robot` reached after `since_ms` (unix ms), in the server's history.
  long long reached_by(const std::string& robot, std::int64_t since_ms) const {
    return count("SELECT COUNT(*) FROM goal_transitions WHERE to_state = 'reached' AND robot = '" +
                     robot + "' AND time_ms > ?1",
                 {since_ms});
  }

  // The ground truth of lf-sim after SIGINT.
  nlohmann::json stop_sim() {
    ::kill(sim_->pid(), SIGINT);
    return finish_sim(*sim_, dir_ / "sim.json", 60s);
  }

  NetnsLan lan_;
  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
  const std::string fleet_ = std::string(LF_SOURCE_DIR) + "/examples/arena16.json";
  nlohmann::json network_;
  int servers_started_ = 0;
  int loss_per_mille_ = 0;
  std::unique_ptr<ChildProcess> server_, sim_;
  std::vector<std::unique_ptr<ChildProcess>> agents_;
};

TEST_F(FleetAcrossHosts, SixteenRobotsOnFourAgentHostsReachLifelongGoals) {
  start_fleet();
  const auto missions = start_missions(32, 150);
  ASSERT_EQ(missions->wait_exit(200s), std::optional<int>(0)) << missions->log() << "\nserver:\n"
                                                              << server_->log() << "\nsim:\n"
                                                              << sim_->log();
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir_ / "missiond.json"));
  EXPECT_EQ(summary["ended_by"], "goals") << summary.dump(2);
  EXPECT_GE(summary["counts"]["reached"].get<int>(), 32) << summary.dump(2);

  // The history on the server's host holds them (the store writes behind the goal events that
  // lf-missiond counts, so it may trail them briefly), and every agent host's robots are seen.
  const auto by = std::chrono::steady_clock::now() + 10s;
  while (count("SELECT COUNT(*) FROM goal_transitions WHERE to_state = 'reached'") < 32 &&
         std::chrono::steady_clock::now() < by)
    std::this_thread::sleep_for(100ms);
  EXPECT_GE(count("SELECT COUNT(*) FROM goal_transitions WHERE to_state = 'reached'"), 32);
  ChildProcess status(
      lan_.on("operator", {LFCTL_BINARY, "--server", server_address(), "--json", "status"}),
      dir_ / "status.log");
  ASSERT_EQ(status.wait_exit(20s), std::optional<int>(0)) << status.log();
  const nlohmann::json state = nlohmann::json::parse(status.log());
  int tracked = 0;
  for (const auto& robot : state["robots"]) tracked += robot["position"].is_null() ? 0 : 1;
  EXPECT_EQ(tracked, kAgentHosts * kRobotsPerHost) << state.dump(2);

  const nlohmann::json ground_truth = stop_sim();
  EXPECT_EQ(ground_truth["collision_events"], 0) << ground_truth["collisions"].dump();
}

std::int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Fault (a): the path between agents2 and the server's host goes down for 3 s, while agents2
// still reaches motion capture and its robots (lf-sim stands in for both, and on board or at a base
// station they do not go through the server's link). Its agents hear no heartbeat and stop their
// robots; the server hears no states and marks them lost; when the path is back they rejoin and
// reach goals again. No goal is lost and nobody collides.
TEST_F(FleetAcrossHosts, AnAgentHostCutOffFromTheServerForThreeSecondsStopsItsRobotsAndRejoins) {
  start_fleet();
  const auto missions = start_missions(100000, 75);
  wait_until_flying();
  const std::int64_t cut_at = unix_ms();
  ASSERT_TRUE(lan_.set_path("agents2", "server", false));
  std::this_thread::sleep_for(3s);
  ASSERT_TRUE(lan_.set_path("agents2", "server", true));
  const std::int64_t back_at = unix_ms();

  ASSERT_EQ(missions->wait_exit(120s), std::optional<int>(0)) << missions->log();
  const std::string agent_log = agents_[1]->log();
  EXPECT_NE(agent_log.find("every robot stops (failsafe)"), std::string::npos) << agent_log;
  EXPECT_NE(agent_log.find("the server's heartbeat is back"), std::string::npos) << agent_log;
  for (int i = 5; i <= 8; ++i) {
    const std::string robot = robot_name(i);
    // Lost while cut off, found again after; each robot reaches a goal once it is back.
    EXPECT_GE(count("SELECT COUNT(*) FROM events WHERE kind = 'robot_lost' AND robot = '" + robot +
                        "' AND time_ms BETWEEN ?1 AND ?2",
                    {cut_at, back_at + 1000}),
              1)
        << robot;
    EXPECT_GE(count("SELECT COUNT(*) FROM events WHERE kind = 'robot_found' AND robot = '" + robot +
                        "' AND time_ms >= ?1",
                    {back_at - 500}),
              1)
        << robot;
    EXPECT_GE(reached_by(robot, back_at), 1)
        << robot << " reached no goal after the link came back";
  }
  // None of the cut-off robots' goals was given up.
  EXPECT_EQ(count("SELECT COUNT(*) FROM goals WHERE state IN ('failed', 'cancelled') AND robot IN "
                  "('cf05', 'cf06', 'cf07', 'cf08')"),
            0);
  const nlohmann::json ground_truth = stop_sim();
  EXPECT_EQ(ground_truth["collision_events"], 0) << ground_truth["collisions"].dump();
}

// Fault (c): the server's host dies (lf-server killed, its link down) for 5 s and comes back with
// its disk: a new lf-server on the same history. The agents, on their own hosts, hold their
// robots meanwhile and are taken on again; the mission goes on.
TEST_F(FleetAcrossHosts, AServerHostKilledAndRestartedTakesTheFleetOnAgain) {
  start_fleet();
  const auto missions = start_missions(100000, 75);
  wait_until_flying();
  server_->kill_now();
  ASSERT_TRUE(lan_.set_link("server", "lf0", false));
  std::this_thread::sleep_for(5s);
  ASSERT_TRUE(lan_.set_link("server", "lf0", true));
  const std::int64_t restarted_at = unix_ms();
  start_server();

  ASSERT_EQ(missions->wait_exit(120s), std::optional<int>(0)) << missions->log();
  for (const auto& agent : agents_) {
    EXPECT_NE(agent->log().find("every robot stops (failsafe)"), std::string::npos) << agent->log();
    EXPECT_NE(agent->log().find("the server's heartbeat is back"), std::string::npos)
        << agent->log();
  }
  // Every agent host's robots reach goals under the new server.
  for (int host = 1; host <= kAgentHosts; ++host) {
    long long reached = 0;
    for (int i = 1; i <= kRobotsPerHost; ++i)
      reached += reached_by(robot_name((host - 1) * kRobotsPerHost + i), restarted_at);
    EXPECT_GE(reached, 1) << "agents" << host << ": no goal reached after the restart";
  }
  const nlohmann::json ground_truth = stop_sim();
  EXPECT_EQ(ground_truth["collision_events"], 0) << ground_truth["collisions"].dump();
}

// Fault (b): every participant loses 10 % of the packets it sends. Reliable topics (plans, states,
// heartbeats) are repaired, best-effort ones (poses, commands) superseded by the next sample: the
// mission goes on, every agent host's robots reach goals and nobody collides. The goals per minute
// against a run without loss are the network benchmark's to measure.
TEST_F(FleetAcrossHosts, TenPercentOfPacketsLostTheMissionGoesOn) {
  loss_per_mille_ = 100;
  start_fleet();
  const auto missions = start_missions(32, 150);
  ASSERT_EQ(missions->wait_exit(200s), std::optional<int>(0)) << missions->log();
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir_ / "missiond.json"));
  EXPECT_EQ(summary["ended_by"], "goals") << summary.dump(2);
  for (int host = 1; host <= kAgentHosts; ++host) {
    long long reached = 0;
    for (int i = 1; i <= kRobotsPerHost; ++i)
      reached += reached_by(robot_name((host - 1) * kRobotsPerHost + i), 0);
    EXPECT_GE(reached, 1) << "agents" << host << ": no goal reached";
  }
  const nlohmann::json ground_truth = stop_sim();
  EXPECT_EQ(ground_truth["collision_events"], 0) << ground_truth["collisions"].dump();
}

}  // namespace
}  // namespace lf::test
