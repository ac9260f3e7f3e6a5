// The product end to end on loopback: the real lf-server, lf-sim and lf-agent processes in real
// time and a TCP client. Goals posted over the API are reached by the simulated robots, an
// obstacle reported mid-flight is kept clear of, the SQLite history matches, and a server killed
// with SIGKILL mid-mission resumes the same goals after a restart. Domain 190.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "clients/line_client.hpp"
#include "storage/mission_store.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/fleet_waits.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kDomain = 190;
constexpr int kPort = 17190;

using clients::LineClient;

class ServerFleet : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(path("fleet.json")) << square_fleet().dump(2); }
  fs::path path(const std::string& name) const { return dir_ / name; }

  std::unique_ptr<ChildProcess> start_server(const std::string& log) {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{LF_SERVER_BINARY, "--fleet", path("fleet.json").string(),
                                 "--listen", "127.0.0.1:" + std::to_string(kPort), "--db",
                                 path("missions.db").string(), "--domain", std::to_string(kDomain),
                                 "--rate-hz", "10"},
        path(log));
  }

  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

std::map<std::string, json> robots_of(const json& state) {
  std::map<std::string, json> robots;
  for (const auto& robot : state["result"]["robots"]) robots[robot["robot"]] = robot;
  return robots;
}

bool all_seen(const json& state) {
  if (!state.is_object() || state.value("ok", false) != true) return false;
  for (const auto& robot : state["result"]["robots"])
    if (robot["position"].is_null()) return false;
  return true;
}

json goals_to(const double corners[4][2]) {
  json goals = json::array();
  for (int i = 0; i < 4; ++i)
    goals.push_back({{"robot", std::string("cf0").append(std::to_string(i + 1))},
                     {"position", {corners[i][0], corners[i][1], 1.0}}});
  return goals;
}

TEST_F(ServerFleet, GoalsAreReachedObstaclesAvoidedAndMissionsSurviveSigkill) {
  auto server = start_server("lf-server-1.log");
  ChildProcess agent({LF_AGENT_BINARY, "--fleet", path("fleet.json").string(), "--domain",
                      std::to_string(kDomain)},
                     path("lf-agent.log"));
  ChildProcess sim({LF_SIM_BINARY, path("fleet.json").string(), "--domain", std::to_string(kDomain),
                    "--duration-s", "90", "--summary-out", path("summary.json").string()},
                   path("lf-sim.log"));
  ASSERT_TRUE(server->started() && agent.started() && sim.started());
  LineClient client("127.0.0.1", kPort, 10s);
  ASSERT_TRUE(client.connected()) << server->log();
  const auto appear_by = Clock::now() + 15s;
  while (!all_seen(client.request({{"type", "get_state"}})) && Clock::now() < appear_by)
    std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(all_seen(client.request({{"type", "get_state"}}))) << server->log();

  // 1. Diagonal swap through the pole's neighbourhood.
  const double across[4][2] = {{3.5, 3.5}, {0.5, 3.5}, {0.5, 0.5}, {3.5, 0.5}};
  ASSERT_EQ(client.request({{"type", "set_goals"}, {"goals", goals_to(across)}})["ok"], true);
  ASSERT_TRUE(wait_until_goals_done(client, 30s)) << server->log();
  for (const auto& [id, robot] : robots_of(client.request({{"type", "get_state"}}))) {
    const int i = id.back() - '1';
    EXPECT_NEAR(robot["position"][0].get<double>(), across[i][0], 0.15) << id;
    EXPECT_NEAR(robot["position"][1].get<double>(), across[i][1], 0.15) << id;
  }

  // 2. Back, with a sphere reported on the way mid-flight: every position reported afterwards
  //    keeps clear of it (centre distance >= r + its radius, less the tracking allowance).
  const double home[4][2] = {{0.5, 0.5}, {3.5, 0.5}, {3.5, 3.5}, {0.5, 3.5}};
  ASSERT_EQ(client.request({{"type", "set_goals"}, {"goals", goals_to(home)}})["ok"], true);
  std::this_thread::sleep_for(700ms);
  const json sphere = {
      {"id", "balloon"},
      {"shape", {{"type", "sphere"}, {"center", {2.0, 0.9, 1.0}}, {"radius", 0.3}}}};
  ASSERT_EQ(client.request({{"type", "report_obstacles"}, {"obstacles", {sphere}}})["ok"], true);
  std::this_thread::sleep_for(300ms);  // the next plan goes round it
  double closest = 1e9;
  ASSERT_TRUE(wait_until_goals_done(client, 30s, [&](const json& state) {
    for (const auto& robot : state["result"]["robots"]) {
      const double dx = robot["position"][0].get<double>() - 2.0;
      const double dy = robot["position"][1].get<double>() - 0.9;
      const double dz = robot["position"][2].get<double>() - 1.0;
      closest = std::min(closest, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  })) << server->log();
  EXPECT_GE(closest, 0.2 + 0.3 - 0.1);  // r + radius, less 10 cm of tracking error

  // 3. New goals, then kill -9 mid-flight; a new server on the same file resumes them.
  const double sides[4][2] = {{1.2, 0.5}, {3.5, 2.0}, {2.0, 3.5}, {0.5, 2.0}};  // clear of it
  const json set = client.request({{"type", "set_goals"}, {"goals", goals_to(sides)}});
  ASSERT_EQ(set["ok"], true);
  std::set<std::int64_t> pending;
  for (const auto& goal : set["result"]["goals"])
    pending.insert(goal["goal_id"].get<std::int64_t>());
  std::this_thread::sleep_for(600ms);  // the writer commits within its flush interval
  server->kill_now();
  server = start_server("lf-server-2.log");
  LineClient again("127.0.0.1", kPort, 10s);
  ASSERT_TRUE(again.connected()) << server->log();
  std::set<std::int64_t> restored;
  for (const auto& [id, robot] : robots_of(again.request({{"type", "get_state"}})))
    if (!robot["goal"].is_null()) restored.insert(robot["goal"]["goal_id"].get<std::int64_t>());
  EXPECT_FALSE(restored.empty()) << server->log();
  for (const auto id : restored) EXPECT_TRUE(pending.contains(id)) << id;
  ASSERT_TRUE(wait_until_goals_done(again, 30s)) << server->log();
  EXPECT_EQ(again.request({{"type", "get_state"}})["result"]["obstacles"].size(), 1u);  // balloon
  server->stop();
  sim.stop();
  agent.stop();

  // 4. The history in the file: every goal set was reached (the resumed ones after the restart).
  storage::MissionStore store({.path = path("missions.db")});
  storage::HistoryFilter all;
  all.limit = 1000;
  const auto goals = store.goals(all).items;
  EXPECT_EQ(goals.size(), 12u);
  int reached = 0;
  for (const auto& goal : goals) reached += goal.state == storage::GoalState::reached;
  EXPECT_EQ(reached, 12);
  EXPECT_FALSE(store.plans(all).items.empty());
  const json summary = json::parse(read_file(path("summary.json")), nullptr, false);
  ASSERT_TRUE(summary.is_object() && summary.contains("collision_events")) << sim.log();
  EXPECT_EQ(summary["collision_events"], 0) << summary.dump();
}

}  // namespace
}  // namespace lf::test
