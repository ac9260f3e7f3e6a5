// lf-sim --pose-loss with the real processes. Lock-step (lf-sim, lf-agent, lf-play-plan flying an
// lf-plan solution, four multirotors): half the poses are lost, the lost ones are not waited for
// (no command timeout), and the fleet still flies its plan without a collision. Real time (lf-sim
// alone): half the poses of 2 s are lost. Domains 186 and 187.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/sim_summary.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

constexpr auto kRunTimeout = 45s;  // a lock-step run takes a second or two

class PoseLossRun : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Four multirotors crossing to the opposite corners, planned with the real lf-plan.
  void plan() {
    std::ofstream(path("instance.json")) << square_fleet(2).dump(2);
    ChildProcess planner({LF_PLAN_BINARY, path("instance.json"), "-o", path("solution.json")},
                         path("lf-plan.log"));
    ASSERT_TRUE(planner.started());
    ASSERT_EQ(planner.wait_exit(30s), std::optional<int>(0)) << planner.log();
  }

  // Waits for lf-sim and returns its summary (an empty object when it failed).
  json finish(ChildProcess& sim) { return finish_sim(sim, path("summary.json"), kRunTimeout); }

 private:
  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

// The share of the samples lf-sim took that it dropped, and how many it took.
std::pair<double, int> lost_share(const json& summary) {
  const int published = summary["run"]["poses"];
  const int dropped = summary["run"]["poses_dropped"];
  const int taken = published + dropped;
  return {taken > 0 ? static_cast<double>(dropped) / taken : 0.0, taken};
}

TEST_F(PoseLossRun, LockStepLosesHalfThePosesAndWaitsForNoneOfThem) {
  constexpr int kDomain = 186;
  plan();
  const std::string domain = std::to_string(kDomain);
  ChildProcess sim(
      {LF_SIM_BINARY, path("instance.json"), "--domain", domain, "--lockstep", "--wait-for-plans",
       "--end-after-plans-s", "2", "--duration-s", "60", "--startup-timeout-s", "20", "--pose-loss",
       "0.5", "--seed", "3", "--summary-out", path("summary.json")},
      path("lf-sim.log"));
  ChildProcess agent(
      {LF_AGENT_BINARY, "--domain", domain, "--lockstep", "--fleet", path("instance.json")},
      path("lf-agent.log"));
  ChildProcess player({LF_PLAY_PLAN_BINARY, path("instance.json"), path("solution.json"),
                       "--domain", domain, "--lockstep"},
                      path("lf-play-plan.log"));
  ASSERT_TRUE(sim.started() && agent.started() && player.started());
  const json summary = finish(sim);
  EXPECT_EQ(agent.stop(), std::optional<int>(0)) << agent.log();
  EXPECT_EQ(player.stop(), std::optional<int>(0)) << player.log();
  ASSERT_TRUE(summary.contains("run")) << summary.dump();

  EXPECT_EQ(summary["settings"]["pose_loss"], 0.5);
  const auto [share, taken] = lost_share(summary);
  testing::Test::RecordProperty("poses_dropped", summary["run"]["poses_dropped"].dump());
  testing::Test::RecordProperty("poses_taken", std::to_string(taken));
  EXPECT_GT(taken, 4 * 500) << "four robots for more than 5 s at 100 Hz";
  EXPECT_NEAR(share, 0.5, 0.05) << summary["run"].dump();  // about 5 standard deviations
  // A lost pose is owed no command: lf-sim never waited for one in vain.
  EXPECT_EQ(summary["run"]["command_timeouts"], 0) << summary["run"].dump();
  EXPECT_EQ(summary["collision_events"], 0) << summary["collisions"].dump();
  EXPECT_EQ(summary["goals"]["reached"], 4) << summary["goals"].dump();
}

TEST_F(PoseLossRun, RealTimeLosesHalfThePoses) {
  constexpr int kDomain = 187;
  std::ofstream(path("instance.json")) << square_fleet(0).dump(2);
  ChildProcess sim(
      {LF_SIM_BINARY, path("instance.json"), "--domain", std::to_string(kDomain), "--duration-s",
       "2", "--pose-loss", "0.5", "--seed", "3", "--summary-out", path("summary.json")},
      path("lf-sim.log"));
  ASSERT_TRUE(sim.started());
  const json summary = finish(sim);
  ASSERT_TRUE(summary.contains("run")) << summary.dump();
  EXPECT_EQ(summary["mode"], "realtime");
  EXPECT_EQ(summary["settings"]["pose_loss"], 0.5);
  const auto [share, taken] = lost_share(summary);
  EXPECT_GT(taken, 4 * 150) << "four robots for 2 s at 100 Hz";
  EXPECT_NEAR(share, 0.5, 0.1) << summary["run"].dump();  // about 5 standard deviations
}

}  // namespace
}  // namespace lf::test
