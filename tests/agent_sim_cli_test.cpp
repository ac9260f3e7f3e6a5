// The fleet tools' bad-input contract: lf-agent, lf-sim and lf-play-plan reject bad flags, missing
// files and malformed JSON with exit 2 and a first stderr line naming the flag or field, and a
// lock-step lf-sim without agents gives up after its startup timeout (exit 3, domain 185).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kInstance = R"({
  "workspace": {"min": [0, 0, 0], "max": [4, 4, 2]},
  "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2,
  "agents": [{"id": "cf01", "start": [0.5, 0.5, 1.0], "goal": [3.5, 3.5, 1.0]},
             {"id": "cf02", "start": [3.5, 0.5, 1.0], "goal": [0.5, 3.5, 1.0]}]
})";

class FleetToolsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    write("instance.json", kInstance);
    write("malformed.json", R"({"workspace": {"min": [0, 0, 0], "max": [4, 4, 2]},)");
  }

  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  CliRun run(const std::string& binary, const std::vector<std::string>& arguments) const {
    return run_cli(binary, arguments, dir_, 30);
  }

  // Exit 2 and a first stderr line "TOOL: ..." containing every one of `expected`.
  void expect_usage_error(const std::string& binary, const std::string& tool,
                          const std::vector<std::string>& arguments,
                          const std::vector<std::string>& expected) const {
    const CliRun result = run(binary, arguments);
    EXPECT_EQ(result.exit_code, 2) << result.first_error_line;
    EXPECT_EQ(result.first_error_line.rfind(tool + ": ", 0), 0u) << result.first_error_line;
    for (const std::string& part : expected) {
      EXPECT_NE(result.first_error_line.find(part), std::string::npos)
          << "'" << part << "' not in: " << result.first_error_line;
    }
  }

 private:
  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

TEST_F(FleetToolsCli, AgentNamesTheBadFlag) {
  const std::string agent = LF_AGENT_BINARY;
  expect_usage_error(agent, "lf-agent", {}, {"--robots or --fleet"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01", "--rate-hz", "fast"}, {"--rate-hz"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01", "--rate-hz", "5000"}, {"--rate-hz"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01", "--domain", "999"}, {"--domain"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01,,cf02"}, {"--robots", "empty item"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01", "--kind", "boat"}, {"--kind"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01", "--bogus", "1"}, {"'--bogus'"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01", "--lockstep=yes"}, {"--lockstep"});
  expect_usage_error(agent, "lf-agent", {"--robots", "cf01", "--duration-s"}, {"--duration-s"});
  expect_usage_error(agent, "lf-agent", {"--fleet", file("missing.json")},
                     {"--fleet", "cannot read"});
  expect_usage_error(agent, "lf-agent", {"--fleet", file("malformed.json")},
                     {"--fleet", "malformed JSON"});
  expect_usage_error(agent, "lf-agent",
                     {"--fleet", file("instance.json"), "--robots", "cf01,nobody"},
                     {"--robots", "'nobody' is not in --fleet's instance"});
  EXPECT_EQ(run(agent, {"--help"}).exit_code, 0);
}

TEST_F(FleetToolsCli, SimNamesTheBadFlagOrFile) {
  const std::string sim = LF_SIM_BINARY;
  const std::string instance = file("instance.json");
  expect_usage_error(sim, "lf-sim", {}, {"INSTANCE.json"});
  expect_usage_error(sim, "lf-sim", {file("missing.json")}, {"cannot read"});
  expect_usage_error(sim, "lf-sim", {file("malformed.json")}, {"malformed JSON"});
  expect_usage_error(sim, "lf-sim", {instance, "--pose-noise-m", "-1"}, {"--pose-noise-m"});
  expect_usage_error(sim, "lf-sim", {instance, "--wind", "1,2"}, {"--wind", "x,y,z"});
  expect_usage_error(sim, "lf-sim", {instance, "--mass-mismatch", "-1"}, {"--mass-mismatch"});
  expect_usage_error(sim, "lf-sim", {instance, "--lose-tracking", "cf01:soon"},
                     {"--lose-tracking", "seconds"});
  expect_usage_error(sim, "lf-sim", {instance, "--lose-tracking", "cf09:1"},
                     {"--lose-tracking", "cf09"});
  expect_usage_error(sim, "lf-sim", {instance, "--lose-tracking", "cf01:2:1"},
                     {"--lose-tracking", "UNTIL_S"});
  expect_usage_error(sim, "lf-sim", {instance, "--pose-loss", "half"}, {"--pose-loss", "'half'"});
  expect_usage_error(sim, "lf-sim", {instance, "--pose-loss", "-0.1"}, {"--pose-loss", "'-0.1'"});
  expect_usage_error(sim, "lf-sim", {instance, "--pose-loss", "1"},
                     {"--pose-loss", "below 1", "'1'"});
  expect_usage_error(sim, "lf-sim", {instance, "--pose-loss"}, {"--pose-loss", "needs a value"});
  expect_usage_error(sim, "lf-sim", {instance, "--wait-for-plans"}, {"--lockstep"});
  expect_usage_error(sim, "lf-sim", {instance, "--summary-format", "xml"}, {"--summary-format"});
  expect_usage_error(sim, "lf-sim", {instance, instance}, {"only one instance"});
  expect_usage_error(sim, "lf-sim", {instance, "--record", file("no/such/dir/record.json")},
                     {"--record", "cannot write"});
  EXPECT_EQ(run(sim, {"--help"}).exit_code, 0);
}

TEST_F(FleetToolsCli, PlayerRejectsSolutionsThatDoNotFit) {
  const std::string player = LF_PLAY_PLAN_BINARY;
  const std::string instance = file("instance.json");
  const json paths = {{{"id", "cf01"}, {"path", {{0.5, 0.5, 1.0}, {0.6, 0.6, 1.0}}}},
                      {{"id", "cf02"}, {"path", {{3.5, 0.5, 1.0}, {3.4, 0.6, 1.0}}}}};
  const std::string good =
      write("good.json", json({{"status", "solved"}, {"agents", 2}, {"paths", paths}}).dump());
  json moved = paths;
  moved[1]["path"][0] = {2.0, 2.0, 1.0};
  const std::string other =
      write("other.json", json({{"status", "solved"}, {"agents", 2}, {"paths", moved}}).dump());
  const std::string unsolved =
      write("unsolved.json", R"({"status": "unsolved", "agents": 2, "paths": []})");
  expect_usage_error(player, "lf-play-plan", {instance}, {"SOLUTION.json"});
  expect_usage_error(player, "lf-play-plan", {instance, file("missing.json")}, {"cannot read"});
  expect_usage_error(player, "lf-play-plan", {instance, file("malformed.json")},
                     {"malformed JSON"});
  expect_usage_error(player, "lf-play-plan", {instance, unsolved}, {"unsolved"});
  expect_usage_error(player, "lf-play-plan", {instance, other}, {"paths[1] (cf02)", "start"});
  expect_usage_error(player, "lf-play-plan", {instance, good, "--dt", "0"}, {"--dt"});
  expect_usage_error(player, "lf-play-plan", {instance, good, "--plan-id", "0"}, {"--plan-id"});
  expect_usage_error(player, "lf-play-plan", {instance, good, "--lockstep", "--start-delay-s", "1"},
                     {"--start-delay-s"});
}

// Nobody answers: the lock-step simulator stops waiting for the first tick after its startup
// timeout and says what it waited for.
TEST_F(FleetToolsCli, LockstepSimWithoutAgentsGivesUp) {
  const CliRun result = run(LF_SIM_BINARY, {file("instance.json"), "--domain", "185", "--lockstep",
                                            "--startup-timeout-s", "1"});
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("lf-sim: lock-step start: no command within --startup-timeout-s"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("cf01, cf02"), std::string::npos) << result.err;
  EXPECT_EQ(result.out, "");  // no summary of a run that never started
}

}  // namespace
}  // namespace lf::test
