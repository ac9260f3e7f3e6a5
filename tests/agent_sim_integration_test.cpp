// The fleet end to end over Cyclone DDS on loopback: the real lf-sim, lf-agent and lf-play-plan
// processes in lock-step fly an lf-plan solution (multirotors, ground robots) and lose a robot's
// motion capture (failsafe over lf/robot_state); lock-step replays exactly; a short real-time
// run. Domain ids 180..184, one per test.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fleet_api/fleet_dds.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/sim_summary.hpp"

extern char** environ;

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kRunTimeout = 45s;  // a lock-step run takes about a second

// Four robots at the corners of a 4 x 4 m square, each crossing to the opposite corner past a
// pole in the middle; at z = 1 for multirotors, or on the plane z = 0 for ground robots.
json crossing_instance(bool planar) {
  return square_fleet(2, planar);
}

class FleetOverDds : public ::testing::Test {
 protected:
  fs::path path(const std::string& name) const { return dir_ / name; }

  // Writes the instance and plans it with the real lf-plan.
  void plan(const json& instance) {
    std::ofstream(path("instance.json")) << instance.dump(2);
    ChildProcess planner(
        {LF_PLAN_BINARY, path("instance.json").string(), "-o", path("solution.json").string()},
        path("lf-plan.log"));
    ASSERT_TRUE(planner.started());
    ASSERT_EQ(planner.wait_exit(30s), std::optional<int>(0)) << planner.log();
  }

  ChildProcess start_sim(int domain, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> arguments = {LF_SIM_BINARY,
                                          path("instance.json").string(),
                                          "--domain",
                                          std::to_string(domain),
                                          "--lockstep",
                                          "--wait-for-plans",
                                          "--end-after-plans-s",
                                          "2",
                                          "--duration-s",
                                          "60",
                                          "--startup-timeout-s",
                                          "20",
                                          "--summary-out",
                                          path("summary.json").string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return ChildProcess(arguments, path("lf-sim.log"));
  }

  ChildProcess start_agent(int domain, const std::vector<std::string>& robots_flags,
                           const std::string& log) {
    std::vector<std::string> arguments = {LF_AGENT_BINARY, "--domain", std::to_string(domain),
                                          "--lockstep"};
    arguments.insert(arguments.end(), robots_flags.begin(), robots_flags.end());
    return ChildProcess(arguments, path(log));
  }

  ChildProcess start_agent_realtime(int domain, const std::vector<std::string>& robots_flags) {
    std::vector<std::string> arguments = {LF_AGENT_BINARY, "--domain", std::to_string(domain)};
    arguments.insert(arguments.end(), robots_flags.begin(), robots_flags.end());
    return ChildProcess(arguments, path("lf-agent.log"));
  }

  ChildProcess start_player(int domain) {
    return ChildProcess(
        {LF_PLAY_PLAN_BINARY, path("instance.json").string(), path("solution.json").string(),
         "--domain", std::to_string(domain), "--lockstep"},
        path("lf-play-plan.log"));
  }

  // Waits for lf-sim and returns its summary (an empty object when it failed).
  json finish(ChildProcess& sim) { return finish_sim(sim, path("summary.json"), kRunTimeout); }

 private:
  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

// Tracking, separation and arrival of a run that went as planned.
void expect_flown_as_planned(const json& summary) {
  ASSERT_TRUE(summary.contains("tracking")) << summary.dump();
  const double rms = summary["tracking"]["rms_m"];
  const double max = summary["tracking"]["max_m"];
  const double radius = summary["agent_radius_m"];
  testing::Test::RecordProperty("rms_tracking_error_mm", std::to_string(1000 * rms));
  EXPECT_GT(summary["tracking"]["samples"].get<int>(), 1000);
  // The crossing plans pass robots at 2r closing faster than either could brake alone: their
  // safety filters make them give way there, a few centimetres off the plan.
  EXPECT_LT(rms, 0.15);
  EXPECT_EQ(summary["collision_events"], 0) << summary["collisions"].dump();
  EXPECT_GE(summary["min_robot_distance_m"].get<double>(), 2 * radius - 2 * max);
  EXPECT_EQ(summary["goals"]["reached"], 4) << summary["goals"].dump();
  EXPECT_EQ(summary["run"]["command_timeouts"], 0);
  for (const json& robot : summary["tracking"]["robots"]) {
    EXPECT_LT(robot["final_error_m"].get<double>(), 0.03) << robot.dump();  // at rest on the plan
  }
  for (const json& agent : summary["agents"]) {
    EXPECT_EQ(agent["status"], "holding") << agent.dump();
    EXPECT_EQ(agent["plan_id"], 1) << agent.dump();
  }
}

// Two lf-agent processes of two robots each (--fleet with --robots), so the simulator waits on
// both.
TEST_F(FleetOverDds, FourMultirotorsFollowTheirPlanInLockStep) {
  constexpr int kDomain = 180;
  plan(crossing_instance(false));
  ChildProcess sim = start_sim(kDomain);
  // Each knows the fleet's world (the pole), as an agent on board would.
  const std::string fleet = path("instance.json").string();
  ChildProcess first =
      start_agent(kDomain, {"--fleet", fleet, "--robots", "cf01,cf02"}, "lf-agent-1.log");
  ChildProcess second =
      start_agent(kDomain, {"--fleet", fleet, "--robots", "cf03,cf04"}, "lf-agent-2.log");
  ChildProcess player = start_player(kDomain);
  ASSERT_TRUE(sim.started() && first.started() && second.started() && player.started());
  const json summary = finish(sim);
  EXPECT_EQ(first.stop(), std::optional<int>(0)) << first.log();
  EXPECT_EQ(second.stop(), std::optional<int>(0)) << second.log();
  EXPECT_EQ(player.stop(), std::optional<int>(0)) << player.log();
  expect_flown_as_planned(summary);
}

TEST_F(FleetOverDds, FourGroundRobotsFollowTheirPlanInLockStep) {
  constexpr int kDomain = 181;
  plan(crossing_instance(true));
  ChildProcess sim = start_sim(kDomain);
  ChildProcess agent =
      start_agent(kDomain, {"--fleet", path("instance.json").string()}, "lf-agent.log");
  ChildProcess player = start_player(kDomain);
  ASSERT_TRUE(sim.started() && agent.started() && player.started());
  const json summary = finish(sim);
  EXPECT_EQ(agent.stop(), std::optional<int>(0)) << agent.log();
  EXPECT_EQ(player.stop(), std::optional<int>(0)) << player.log();
  expect_flown_as_planned(summary);
  for (const json& robot : summary["goals"]["robots"]) {
    EXPECT_DOUBLE_EQ(robot["final_position"][2].get<double>(), 0.0);  // ground robots stay down
  }
}

struct StateLog {
  std::vector<fleet::RobotState> states;
  std::optional<fleet::TimeNs> first_failsafe_after_tracking(const std::string& robot) const {
    bool tracked = false;
    for (const fleet::RobotState& state : states) {
      if (state.robot != robot) continue;
      tracked |= state.status == fleet::AgentStatus::tracking;
      if (tracked && state.status == fleet::AgentStatus::failsafe) return state.stamp;
    }
    return std::nullopt;
  }
};

// Motion capture loses cf02 at 2 s: its agent, stepping it on the team's clock, reports failsafe
// on lf/robot_state once no pose has come for blind_after (0.15 s), and it stops and descends
// on dead reckoning without running into the pole; the others carry on.
TEST_F(FleetOverDds, AgentReportsFailsafeWhenPosesStop) {
  constexpr int kDomain = 182;
  plan(crossing_instance(false));
  dds::Participant participant({.domain_id = kDomain});
  dds::RobotStateReader states(participant);
  ChildProcess agent =
      start_agent(kDomain, {"--fleet", path("instance.json").string()}, "lf-agent.log");
  // Volatile: only states written after this reader matched the agent's writer reach it, and a
  // lock-step run is over in a fraction of a second.
  ASSERT_TRUE(states.wait_for_writers(1, 20s)) << agent.log();
  ChildProcess sim = start_sim(kDomain, {"--lose-tracking", "cf02:2"});
  ChildProcess player = start_player(kDomain);
  ASSERT_TRUE(sim.started() && agent.started() && player.started());
  StateLog log;
  const Clock::time_point deadline = Clock::now() + kRunTimeout;
  while (!sim.wait_exit(0s) && Clock::now() < deadline) {
    if (!states.wait_for_data(50ms)) continue;
    for (fleet::RobotState& state : states.take()) log.states.push_back(std::move(state));
  }
  const json summary = finish(sim);
  EXPECT_EQ(agent.stop(), std::optional<int>(0)) << agent.log();
  EXPECT_EQ(player.stop(), std::optional<int>(0)) << player.log();

  const std::optional<fleet::TimeNs> onset = log.first_failsafe_after_tracking("cf02");
  ASSERT_TRUE(onset.has_value()) << "no failsafe state of cf02 heard among " << log.states.size();
  EXPECT_GE(fleet::seconds(*onset), 2.15);  // blind_after (0.15 s) after the last pose
  EXPECT_LE(fleet::seconds(*onset), 2.35);
  EXPECT_FALSE(log.first_failsafe_after_tracking("cf01").has_value());

  ASSERT_TRUE(summary.contains("agents")) << summary.dump();
  EXPECT_EQ(summary["agents"][1]["id"], "cf02");
  EXPECT_EQ(summary["agents"][1]["status"], "failsafe");
  EXPECT_EQ(summary["agents"][1]["failsafe_onsets_s"].size(), 1u);
  EXPECT_LT(summary["goals"]["robots"][1]["final_position"][2].get<double>(), 0.97);  // descends
  // The others keep clear of where cf02 was last seen (their safety filters): one whose plan
  // crosses that place may stop short of its goal, but none waits for cf02 or collides.
  EXPECT_GE(summary["goals"]["reached"].get<int>(), 2);
  EXPECT_EQ(summary["collision_events"], 0) << summary["collisions"].dump();
  EXPECT_EQ(summary["run"]["command_timeouts"], 0);  // a lost robot is not waited for
}

// Lock-step is deterministic: a second run of the same instance, plan and seed records the same
// ground-truth trajectories, whatever the timing of the processes and the wire.
TEST_F(FleetOverDds, LockStepRunsReplayExactly) {
  constexpr int kDomain = 184;
  plan(crossing_instance(false));
  std::vector<std::string> recordings;
  for (int run = 0; run < 2; ++run) {
    const std::string record =
        path(std::string("record").append(std::to_string(run)).append(".json"));
    ChildProcess sim = start_sim(kDomain, {"--record", record});
    ChildProcess agent =
        start_agent(kDomain, {"--fleet", path("instance.json").string()}, "lf-agent.log");
    ChildProcess player = start_player(kDomain);
    ASSERT_TRUE(sim.started() && agent.started() && player.started());
    finish(sim);
    EXPECT_EQ(agent.stop(), std::optional<int>(0)) << agent.log();
    EXPECT_EQ(player.stop(), std::optional<int>(0)) << player.log();
    recordings.push_back(read_file(record));
  }
  ASSERT_FALSE(recordings[0].empty());
  EXPECT_TRUE(recordings[0] == recordings[1]);
}

// Real time: the fleet clock drives both sides; a short run checks that the loops serve poses
// and commands and that every process stops cleanly on SIGTERM.
TEST_F(FleetOverDds, RealTimeRunServesCommandsAndStopsCleanly) {
  constexpr int kDomain = 183;
  plan(crossing_instance(false));
  ChildProcess agent = start_agent_realtime(kDomain, {"--fleet", path("instance.json").string()});
  ChildProcess player(
      {LF_PLAY_PLAN_BINARY, path("instance.json").string(), path("solution.json").string(),
       "--domain", std::to_string(kDomain), "--start-delay-s", "0.5"},
      path("lf-play-plan.log"));
  ChildProcess sim(
      {LF_SIM_BINARY, path("instance.json").string(), "--domain", std::to_string(kDomain),
       "--duration-s", "2.5", "--summary-out", path("summary.json").string()},
      path("lf-sim.log"));
  ASSERT_TRUE(sim.started() && agent.started() && player.started());
  const json summary = finish(sim);
  EXPECT_EQ(agent.stop(), std::optional<int>(0)) << agent.log();
  EXPECT_EQ(player.stop(), std::optional<int>(0)) << player.log();
  ASSERT_TRUE(summary.contains("run")) << summary.dump();
  EXPECT_EQ(summary["mode"], "realtime");
  EXPECT_GT(summary["run"]["commands_applied"].get<int>(), 4 * 100);  // > 1 s of 100 Hz
  for (const json& agent_report : summary["agents"]) {
    EXPECT_EQ(agent_report["plan_id"], 1) << agent_report.dump();
    EXPECT_EQ(agent_report["status"], "tracking") << agent_report.dump();
  }
  EXPECT_EQ(summary["collision_events"], 0);
}

}  // namespace
}  // namespace lf::test
