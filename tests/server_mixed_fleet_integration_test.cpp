// A mixed fleet end to end on loopback (issue 32): the real lf-server, lf-sim and lf-agent on
// examples/mixed_arena.json (large and small multirotors, ground robots), each robot of its own
// size, speed and kind. Every robot reaches the goal the file gives it, the state report shows
// each robot's own kind and radius, and the simulator's ground truth (bodies, each pair's own
// envelope) records no collision. Domain 196.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "clients/line_client.hpp"
#include "scenario/scenario_file.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/fleet_waits.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

constexpr int kDomain = 196;
constexpr int kPort = 17196;

TEST(MixedFleetIntegration, EveryRobotReachesItsGoalWithNoCollision) {
  const ScratchDir scratch;
  const fs::path fleet_file = scratch.path() / "fleet.json";
  fs::copy_file(LF_SOURCE_DIR "/examples/mixed_arena.json", fleet_file);
  const scenario::Scenario fleet = scenario::read_scenario_file(fleet_file);
  ChildProcess server(
      {LF_SERVER_BINARY, "--fleet", fleet_file.string(), "--listen",
       "127.0.0.1:" + std::to_string(kPort), "--db", (scratch.path() / "m.db").string(), "--domain",
       std::to_string(kDomain), "--rate-hz", "10"},
      scratch.path() / "lf-server.log");
  ChildProcess agent(
      {LF_AGENT_BINARY, "--fleet", fleet_file.string(), "--domain", std::to_string(kDomain)},
      scratch.path() / "lf-agent.log");
  const fs::path summary_file = scratch.path() / "summary.json";
  ChildProcess sim({LF_SIM_BINARY, fleet_file.string(), "--domain", std::to_string(kDomain),
                    "--duration-s", "120", "--summary-out", summary_file.string()},
                   scratch.path() / "lf-sim.log");
  ASSERT_TRUE(server.started() && agent.started() && sim.started());
  clients::LineClient client("127.0.0.1", kPort, 10s);
  ASSERT_TRUE(client.connected()) << server.log();
  ASSERT_TRUE(wait_until_seen(client, 15s)) << server.log();
  const json first = client.request({{"type", "get_state"}});
  std::map<std::string, json> reported;
  for (const auto& robot : first["result"]["robots"]) reported[robot["robot"]] = robot;
  EXPECT_EQ(reported["ug1"]["kind"], "ground");
  EXPECT_DOUBLE_EQ(reported["ug1"]["radius"].get<double>(), 0.25);
  EXPECT_EQ(reported["sm1"]["kind"], "multirotor");
  EXPECT_DOUBLE_EQ(reported["sm1"]["radius"].get<double>(), 0.1);

  json goals = json::array();
  for (const auto& robot : fleet.agents)
    goals.push_back(
        {{"robot", robot.id}, {"position", {robot.goal.x(), robot.goal.y(), robot.goal.z()}}});
  const json set = client.request({{"type", "set_goals"}, {"goals", goals}});
  ASSERT_EQ(set["ok"], true) << set.dump();
  ASSERT_TRUE(wait_until_goals_done(client, 80s))
      << client.request({{"type", "get_state"}}).dump() << "\n"
      << server.log();
  const json last = client.request({{"type", "get_state"}});
  for (const auto& robot : last["result"]["robots"]) {
    const std::string id = robot["robot"];
    for (const auto& agent_in_file : fleet.agents) {
      if (agent_in_file.id != id) continue;
      for (int axis = 0; axis < 3; ++axis)
        EXPECT_NEAR(robot["position"][axis].get<double>(), agent_in_file.goal[axis], 0.15) << id;
    }
  }
  server.stop();
  sim.stop();
  agent.stop();
  const json summary = json::parse(read_file(summary_file), nullptr, false);
  ASSERT_TRUE(summary.is_object() && summary.contains("collision_events")) << sim.log();
  EXPECT_EQ(summary["collision_events"], 0) << summary.dump();
}

}  // namespace
}  // namespace lf::test
