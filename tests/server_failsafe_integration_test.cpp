// The fleet when lf-server dies: the real lf-server, lf-agent and lf-sim on loopback in real time,
// 16 multirotors flying to their goals among 4 people that lf-sim reports to the server. The server
// is killed (SIGKILL) mid-flight: every robot must notice (no heartbeat for 0.5 s), report
// failsafe and stop within its braking distance, with no collision; a server started again on
// the same history takes the fleet on and the pending goals are reached, or wait for the people
// walking across them.
// Domain 229, port 17329.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "clients/line_client.hpp"
#include "fleet_api/fleet_dds.hpp"
#include "storage/mission_store.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/fleet_waits.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using clients::LineClient;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kDomain = 229;
constexpr int kPort = 17329;
// The multirotors' braking in lf-agent's safety filter (control::multirotor_safety_options()).
constexpr double kBraking = 3.5;

std::vector<std::string> server_arguments(const fs::path& dir) {
  return {LF_SERVER_BINARY,
          "--fleet",
          (dir / "fleet.json").string(),
          "--listen",
          "127.0.0.1:" + std::to_string(kPort),
          "--db",
          (dir / "missions.db").string(),
          "--domain",
          std::to_string(kDomain),
          "--rate-hz",
          "10"};
}

// Every robot's newest state, read over DDS as any monitoring tool would.
class StateWatch {
 public:
  StateWatch() : participant_({.domain_id = kDomain}), states_(participant_) {}

  // Takes what came; for each robot, when it first reported failsafe after `since` and where it
  // was then, and the newest state.
  void poll(Clock::time_point since) {
    for (const fleet::RobotState& state : states_.take()) {
      newest_[state.robot] = state;
      if (Clock::now() >= since && state.status == fleet::AgentStatus::failsafe &&
          !failsafe_.count(state.robot))
        failsafe_[state.robot] = {Clock::now(), state};
    }
  }
  struct Onset {
    Clock::time_point at;
    fleet::RobotState state;
  };
  const std::map<std::string, fleet::RobotState>& newest() const { return newest_; }
  const std::map<std::string, Onset>& failsafe() const { return failsafe_; }

 private:
  dds::Participant participant_;
  dds::RobotStateReader states_;
  std::map<std::string, fleet::RobotState> newest_;
  std::map<std::string, Onset> failsafe_;
};

// A robot that still has a goal: where it is and where its goal is.
struct Unfinished {
  std::string robot;
  Eigen::Vector3d position;
  Eigen::Vector3d goal;
  std::string status;
};

// A position of the server's state; not a number while the server has not heard of the robot.
Eigen::Vector3d vector_of(const json& v) {
  if (!v.is_array() || v.size() != 3) return Eigen::Vector3d::Constant(std::nan(""));
  return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

// The robots with a goal in the server's state; `crossed` keeps, for each, the newest time a
// person reported to the server was within kCrossing of its goal (horizontally).
constexpr double kCrossing = 1.5;  // m: closer than this, refuges keep robots off a goal
std::vector<Unfinished> unfinished_robots(LineClient& client,
                                          std::map<std::string, Clock::time_point>& crossed) {
  const json state = client.request({{"type", "get_state"}});
  std::vector<Unfinished> unfinished;
  for (const auto& robot : state["result"]["robots"]) {
    if (robot["goal"].is_null()) continue;
    Unfinished u{robot["robot"], vector_of(robot["position"]), vector_of(robot["goal"]["position"]),
                 robot["status"]};
    for (const auto& obstacle : state["result"]["obstacles"]) {
      if (obstacle["velocity"].is_null() || obstacle["shape"]["type"] != "cylinder") continue;
      const auto& c = obstacle["shape"]["center"];
      const Eigen::Vector2d centre(c[0].get<double>(), c[1].get<double>());
      if ((centre - u.goal.head<2>()).norm() < kCrossing) crossed[u.robot] = Clock::now();
    }
    unfinished.push_back(std::move(u));
  }
  return unfinished;
}

// Sends every robot of `fleet` to its goal over TCP.
void set_every_goal(const json& fleet, const std::string& logs) {
  LineClient client("127.0.0.1", kPort, 10s);
  ASSERT_TRUE(client.connected()) << logs;
  ASSERT_TRUE(wait_until_seen(client, 20s)) << logs;
  json goals = json::array();
  for (const auto& a : fleet["agents"])
    goals.push_back({{"robot", a["id"]}, {"position", a["goal"]}});
  const json set = client.request({{"type", "set_goals"}, {"goals", goals}});
  ASSERT_EQ(set["ok"], true) << set.dump();
}

void watch_for(StateWatch& watch, Clock::duration how_long, Clock::time_point failsafe_since) {
  for (auto until = Clock::now() + how_long; Clock::now() < until;) {
    watch.poll(failsafe_since);
    std::this_thread::sleep_for(10ms);
  }
}

// Every robot noticed the dead server within 1 s, braked to a stop within its braking distance
// from where it noticed, and stays in failsafe.
void expect_every_robot_stopped(const StateWatch& watch, Clock::time_point killed) {
  for (const auto& [robot, state] : watch.newest()) {
    ASSERT_TRUE(watch.failsafe().count(robot)) << robot << " never reported failsafe";
    const auto& onset = watch.failsafe().at(robot);
    const double noticed_s = std::chrono::duration<double>(onset.at - killed).count();
    EXPECT_LT(noticed_s, 1.0) << robot << " noticed the dead server late";
    const double v = onset.state.velocity.norm();
    const double travelled = (state.position - onset.state.position).norm();
    // Braking at kBraking from v, plus what the reference and the 10 Hz states lag.
    EXPECT_LT(travelled, v * v / (2 * kBraking) + 0.2)
        << robot << " went on " << travelled << " m from " << v << " m/s";
    EXPECT_LT(state.velocity.norm(), 0.1) << robot << " did not stop";
    EXPECT_EQ(state.status, fleet::AgentStatus::failsafe) << robot;
  }
}

// The restarted server takes every pending goal on. Each is reached, in its history too, or
// still waiting because people keep walking across it: its robot waits at a refuge by it (rings
// out to 10 travel distances) and a person was within kCrossing of it in the last 5 s. With
// lf-sim's seed 3 two of the four people walk up and down the strip by the wall x = 6 for the
// whole run, across four of the goals, so those may wait for the whole 90 s.
void expect_every_goal_reached_or_waiting(const fs::path& dir, ChildProcess& server,
                                          double refuge_reach) {
  std::size_t short_of_goal = 0;
  {
    LineClient client("127.0.0.1", kPort, 10s);
    ASSERT_TRUE(client.connected()) << server.log();
    const auto deadline = Clock::now() + 90s;
    std::map<std::string, Clock::time_point> crossed;
    std::vector<Unfinished> unfinished(16);
    while (Clock::now() < deadline && !(unfinished = unfinished_robots(client, crossed)).empty())
      std::this_thread::sleep_for(200ms);
    for (const Unfinished& u : unfinished) {
      const double away = (u.position - u.goal).norm();
      const bool person_near = crossed.count(u.robot) && Clock::now() - crossed[u.robot] < 5s;
      const bool planned = u.status == "tracking" || u.status == "holding";
      EXPECT_TRUE(away <= refuge_reach && person_near && planned)
          << u.robot << " is " << away << " m from its goal " << u.goal.transpose() << " ("
          << u.status << "), "
          << (person_near ? "with a person near the goal" : "with nobody near the goal for 5 s")
          << "\n"
          << server.log();
    }
    short_of_goal = unfinished.size();
  }
  server.stop();
  storage::MissionStore store({.path = dir / "missions.db"});
  storage::HistoryFilter all;
  all.limit = 1000;
  std::size_t reached = 0;
  for (const auto& goal : store.goals(all).items)
    reached += goal.state == storage::GoalState::reached;
  EXPECT_EQ(reached, 16 - short_of_goal) << "the history disagrees with the server's state";
}

// Robots may not touch each other or the poles. People may walk into robots that the dead
// server left standing; whose fault each contact was is counted by the fleet benchmark (passive
// safety needs the people's reports, which stop with the server: docs/safety.md).
void expect_no_robot_collision(const fs::path& summary_file) {
  const json summary = json::parse(read_file(summary_file), nullptr, false);
  ASSERT_TRUE(summary.is_object() && summary.contains("collisions"));
  const json& truth = summary["collisions"]["summary"];
  EXPECT_EQ(truth["robot_robot_collisions"], 0) << truth.dump();
  EXPECT_EQ(truth["robot_obstacle_collisions"], 0) << truth.dump();
}

TEST(ServerFailsafe, AKilledServerStopsTheFleetSafelyAndARestartedOneFinishesItsGoals) {
  const ScratchDir scratch;
  const fs::path dir = scratch.path();
  json fleet = json::parse(read_file(fs::path(LF_SOURCE_DIR) / "examples" / "arena16.json"));
  std::ofstream(dir / "fleet.json") << fleet.dump(2);
  auto server = std::make_unique<ChildProcess>(server_arguments(dir), dir / "lf-server.log");
  ChildProcess agent({LF_AGENT_BINARY, "--fleet", (dir / "fleet.json").string(), "--domain",
                      std::to_string(kDomain)},
                     dir / "lf-agent.log");
  ChildProcess sim(
      {LF_SIM_BINARY, (dir / "fleet.json").string(), "--domain", std::to_string(kDomain),
       "--random-pedestrians", "4", "--seed", "3", "--report-obstacles",
       "127.0.0.1:" + std::to_string(kPort), "--duration-s", "120", "--summary-out",
       (dir / "summary.json").string(), "--record", (dir / "recording.json").string()},
      dir / "lf-sim.log");
  ASSERT_TRUE(server->started() && agent.started() && sim.started());
  StateWatch watch;
  set_every_goal(fleet, server->log() + agent.log());
  watch_for(watch, 2500ms, Clock::time_point::max());  // mid-flight: they have set off
  // Killed while some robot flies faster than 0.3 m/s (within 10 s more: people may hold the
  // fleet a while at the start, longer on a loaded machine).
  const auto fastest_now = [&] {
    double fastest = 0;
    for (const auto& [robot, state] : watch.newest())
      fastest = std::max(fastest, state.velocity.norm());
    return fastest;
  };
  for (auto until = Clock::now() + 10s; fastest_now() <= 0.3 && Clock::now() < until;)
    watch_for(watch, 50ms, Clock::time_point::max());
  ASSERT_EQ(watch.newest().size(), 16u);
  EXPECT_GT(fastest_now(), 0.3) << "the fleet should have been flying when the server died";

  server->kill_now();
  const Clock::time_point killed = Clock::now();
  watch_for(watch, 4s, killed);
  expect_every_robot_stopped(watch, killed);

  server = std::make_unique<ChildProcess>(server_arguments(dir), dir / "lf-server-2.log");
  ASSERT_TRUE(server->started());
  expect_every_goal_reached_or_waiting(dir, *server,
                                       10 * fleet["travel_distance"].get<double>() + 0.1);
  sim.stop();
  agent.stop();
  expect_no_robot_collision(dir / "summary.json");
}

}  // namespace
}  // namespace lf::test
