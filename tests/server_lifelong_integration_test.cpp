// The fleet keeps doing its job, for good: the real lf-server, lf-agent and lf-sim on loopback in
// real time, driven over TCP. Nine robots go back and forth 20 times between two tight grids
// that interleave (goals 0.41 m from the other grid's points, 2r = 0.4 m), the case where a robot
// that reached its goal used to block a neighbour's goal and every later replan failed; and a
// planner that keeps failing for a cause outside it says so and recovers once the cause is gone.
// Domains 219, 220 and 225, ports 17319, 17320 and 17325.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "clients/line_client.hpp"
#include "storage/mission_store.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/fleet_waits.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using clients::LineClient;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// A 3 x 3 grid 0.5 m apart in x and 0.65 m in y (lf-missiond's minimum spacing, and arena16's
// start grid), and the same grid shifted by half a cell in both.
json grid(bool shifted) {
  json points = json::array();
  for (int i = 0; i < 9; ++i) {
    const double x = 1.0 + 0.5 * (i % 3) + (shifted ? 0.25 : 0.0);
    const double y = 1.0 + 0.65 * (i / 3) + (shifted ? 0.325 : 0.0);
    points.push_back({x, y, 1.0});
  }
  return points;
}

std::string robot_name(int i) {
  return std::string("cf0").append(std::to_string(i + 1));
}

json grid_fleet() {
  json agents = json::array();
  const json starts = grid(false), goals = grid(true);
  for (int i = 0; i < 9; ++i)
    agents.push_back({{"id", robot_name(i)}, {"start", starts[i]}, {"goal", goals[i]}});
  return {{"workspace", {{"min", {0, 0, 0}}, {"max", {4, 4, 2}}}},
          {"obstacles", json::array()},
          {"agent_radius", 0.2},
          {"target_radius", 0.1},
          {"travel_distance", 0.2},
          {"agents", agents}};
}

class Fleet {
 public:
  Fleet(const fs::path& dir, const json& fleet, int domain, int port)
      : port_(port),
        server_({LF_SERVER_BINARY, "--fleet", write(dir / "fleet.json", fleet), "--listen",
                 "127.0.0.1:" + std::to_string(port), "--db", (dir / "missions.db").string(),
                 "--domain", std::to_string(domain), "--rate-hz", "10"},
                dir / "lf-server.log"),
        agent_({LF_AGENT_BINARY, "--fleet", (dir / "fleet.json").string(), "--domain",
                std::to_string(domain)},
               dir / "lf-agent.log"),
        sim_({LF_SIM_BINARY, (dir / "fleet.json").string(), "--domain", std::to_string(domain),
              "--duration-s", "600", "--summary-out", (dir / "summary.json").string()},
             dir / "lf-sim.log") {}

  bool started() const { return server_.started() && agent_.started() && sim_.started(); }
  int port() const { return port_; }
  std::string logs() const { return server_.log() + agent_.log(); }
  void stop() {
    server_.stop();
    sim_.stop();
    agent_.stop();
  }

 private:
  static std::string write(const fs::path& file, const json& fleet) {
    std::ofstream(file) << fleet.dump(2);
    return file.string();
  }

  int port_;
  ChildProcess server_, agent_, sim_;
};

// Polls get_state until no goal is active; the robots still active when `patience` runs out.
std::vector<std::string> wait_until_goals_done(LineClient& client, Clock::duration patience) {
  const auto deadline = Clock::now() + patience;
  std::vector<std::string> active;
  do {
    active.clear();
    const json state = client.request({{"type", "get_state"}});
    for (const auto& robot : state["result"]["robots"])
      if (!robot["goal"].is_null()) active.push_back(robot["robot"]);
    if (active.empty()) return active;
    std::this_thread::sleep_for(100ms);
  } while (Clock::now() < deadline);
  return active;
}

// arena16's robots with their goal grid 2.5 m nearer and no poles: two 2 x 8 grids 0.5 m by
// 0.65 m, every robot crossing to the other end of the other grid.
json crossing_fleet() {
  json fleet = json::parse(read_file(fs::path(LF_SOURCE_DIR) / "examples" / "arena16.json"));
  fleet["workspace"]["max"][0] = 4;
  fleet["obstacles"] = json::array();
  for (auto& agent : fleet["agents"]) agent["goal"][0] = agent["goal"][0].get<double>() - 2.5;
  return fleet;
}

// Sends every robot of `fleet_file` to its goal and back to its start, `round_trips` times, each
// time waiting for every goal to be reached; then every goal in the history was reached and the
// simulator saw no collision.
void go_back_and_forth(const json& fleet_file, int round_trips, int domain, int port) {
  const ScratchDir scratch;
  Fleet fleet(scratch.path(), fleet_file, domain, port);
  ASSERT_TRUE(fleet.started());
  LineClient client("127.0.0.1", fleet.port(), 10s);
  ASSERT_TRUE(client.connected()) << fleet.logs();
  ASSERT_TRUE(wait_until_seen(client, 15s)) << fleet.logs();
  const int trips = 2 * round_trips;
  const std::size_t robots = fleet_file["agents"].size();
  for (int trip = 0; trip < trips; ++trip) {
    json goals = json::array();
    for (const auto& agent : fleet_file["agents"])
      goals.push_back({{"robot", agent["id"]}, {"position", agent[trip % 2 ? "start" : "goal"]}});
    const json set = client.request({{"type", "set_goals"}, {"goals", goals}});
    ASSERT_EQ(set["ok"], true) << set.dump();
    const auto stuck = wait_until_goals_done(client, 30s);
    const json planner = client.request({{"type", "get_state"}})["result"]["planner"];
    ASSERT_TRUE(stuck.empty()) << "trip " << trip << ": " << stuck.size()
                               << " robots never reached their goals; planner " << planner.dump();
  }
  fleet.stop();

  storage::MissionStore store({.path = scratch.path() / "missions.db"});
  storage::HistoryFilter all;
  all.limit = 1000;
  const auto goals = store.goals(all).items;
  ASSERT_EQ(goals.size(), robots * trips);
  for (const auto& goal : goals)
    EXPECT_EQ(goal.state, storage::GoalState::reached) << goal.robot << " goal " << goal.goal_id;
  const json summary = json::parse(read_file(scratch.path() / "summary.json"), nullptr, false);
  ASSERT_TRUE(summary.is_object() && summary.contains("collision_events"));
  EXPECT_EQ(summary["collision_events"], 0) << summary.dump();
}

TEST(ServerLifelong, TwentyRoundTripsBetweenInterleavedGridsReachEveryGoal) {
  go_back_and_forth(grid_fleet(), 20, 219, 17319);
}

TEST(ServerLifelong, TenRoundTripsAcrossArena16sGridsReachEveryGoal) {
  go_back_and_forth(crossing_fleet(), 10, 225, 17325);
}

// Replans that fail for a cause outside the planner (here a reported box over a robot, beyond
// what start repair may move it) are reported: a planner_degraded event with the planner's
// reason, get_state's health and last_message; once the box is removed the planner recovers.
TEST(ServerLifelong, APlannerThatKeepsFailingSaysSoAndRecoversWhenTheCauseGoes) {
  const ScratchDir scratch;
  Fleet fleet(scratch.path(), json::parse(kTwoMultirotorFleet), 220, 17320);
  ASSERT_TRUE(fleet.started());
  LineClient client("127.0.0.1", fleet.port(), 10s);
  ASSERT_TRUE(client.connected()) << fleet.logs();
  ASSERT_TRUE(wait_until_seen(client, 15s)) << fleet.logs();
  ASSERT_EQ(client.request({{"type", "subscribe"},
                            {"streams", json::array({{{"stream", "server_events"}}})}})["ok"],
            true);
  const json planner_before = client.request({{"type", "get_state"}})["result"]["planner"];
  EXPECT_EQ(planner_before["health"], "ok") << planner_before.dump();

  const json box = {{"id", "tarp"},
                    {"shape", {{"type", "box"}, {"min", {0, 0, 0}}, {"max", {2, 2, 2}}}}};
  ASSERT_EQ(client.request({{"type", "report_obstacles"}, {"obstacles", {box}}})["ok"], true);
  const auto event_of_kind = [&](const std::string& kind) -> std::optional<json> {
    for (const json& event : client.events())
      if (event.value("stream", "") == "server_events" && event["data"]["kind"] == kind)
        return event["data"];
    return std::nullopt;
  };
  const auto wait_for_health = [&](const std::string& health) {
    json planner;
    const auto deadline = Clock::now() + 10s;
    while (Clock::now() < deadline) {
      planner = client.request({{"type", "get_state"}})["result"]["planner"];
      if (planner["health"] == health) break;
      std::this_thread::sleep_for(100ms);
    }
    return planner;
  };
  const json degraded = wait_for_health("degraded");
  ASSERT_EQ(degraded["health"], "degraded") << degraded.dump();
  EXPECT_GE(degraded["statistics"]["failed_in_a_row"].get<int>(), 10);
  EXPECT_NE(degraded["statistics"]["last_message"].get<std::string>().find("cf01"),
            std::string::npos)
      << degraded.dump();
  std::this_thread::sleep_for(300ms);  // the housekeeper reports it within 100 ms
  client.request({{"type", "get_state"}});
  const auto event = event_of_kind("planner_degraded");
  ASSERT_TRUE(event.has_value()) << json(client.events()).dump();
  EXPECT_NE((*event)["message"].get<std::string>().find("replans in a row failed"),
            std::string::npos);
  const CliRun status =
      run_cli(LFCTL_BINARY, {"--server", "127.0.0.1:" + std::to_string(fleet.port()), "status"},
              scratch.path());
  EXPECT_NE(status.out.find("degraded: "), std::string::npos) << status.out;

  ASSERT_EQ(client.request({{"type", "remove_obstacles"}, {"ids", {"tarp"}}})["ok"], true);
  const json recovered = wait_for_health("ok");
  EXPECT_EQ(recovered["health"], "ok") << recovered.dump();
  EXPECT_EQ(recovered["statistics"]["failed_in_a_row"], 0);
  std::this_thread::sleep_for(300ms);
  client.request({{"type", "get_state"}});
  EXPECT_TRUE(event_of_kind("planner_recovered").has_value()) << json(client.events()).dump();
}

}  // namespace
}  // namespace lf::test
