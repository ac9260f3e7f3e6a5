// DDS Security (issue 29): a fleet on a secure domain, with the test PKI that
// scripts/make_dds_certs.sh makes, flies its plans (lf-play-plan, lf-agent and lf-sim in lock step
// on loopback, each with its own certificate and permissions); an agent whose certificate comes
// from another CA is not let in: it hears no pose and lf-sim no command from it.
// Domains 153 and 154.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

class SecureFleet : public ::testing::Test {
 protected:
  fs::path path(const std::string& name) const { return dir_ / name; }

  // The test PKI in dir/`name`, and a network file on loopback that uses it (as the first
  // participant; the others name themselves with --dds-identity).
  void make_certificates(const std::string& name, const std::vector<std::string>& participants) {
    std::vector<std::string> arguments{"/bin/bash",
                                       std::string(LF_SOURCE_DIR) + "/scripts/make_dds_certs.sh",
                                       path(name).string()};
    arguments.insert(arguments.end(), participants.begin(), participants.end());
    ChildProcess script(arguments, path(name + ".log"));
    ASSERT_EQ(script.wait_exit(30s), std::optional<int>(0)) << script.log();
    std::ofstream(path(name + ".json"))
        << json{{"security",
                 {{"directory", name},
                  {"identity", participants.front().substr(0, participants.front().find(':'))}}}}
               .dump();
  }

  void plan() {
    std::ofstream(path("instance.json")) << square_fleet(2).dump(2);
    ChildProcess planner(
        {LF_PLAN_BINARY, path("instance.json").string(), "-o", path("solution.json").string()},
        path("lf-plan.log"));
    ASSERT_EQ(planner.wait_exit(30s), std::optional<int>(0)) << planner.log();
  }

  // `program` on the secure domain as `identity`, with the network file of `pki`.
  std::vector<std::string> secure(std::vector<std::string> program, int domain,
                                  const std::string& pki, const std::string& identity) const {
    program.insert(program.end(),
                   {"--domain", std::to_string(domain), "--dds-network",
                    path(pki + ".json").string(), "--dds-identity", identity, "--lockstep"});
    return program;
  }

  ChildProcess start_sim(int domain, int startup_timeout_s) {
    return ChildProcess(
        secure({LF_SIM_BINARY, path("instance.json").string(), "--wait-for-plans",
                "--end-after-plans-s", "2", "--duration-s", "60", "--startup-timeout-s",
                std::to_string(startup_timeout_s), "--summary-out", path("summary.json").string()},
               domain, "pki", "sim"),
        path("lf-sim.log"));
  }

  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

TEST_F(SecureFleet, ParticipantsWithTheirCertificatesFlyThePlans) {
  constexpr int kDomain = 153;
  make_certificates("pki", {"player:player", "agent:agent", "sim:sim"});
  plan();
  ChildProcess sim = start_sim(kDomain, 20);
  ChildProcess agent(
      secure({LF_AGENT_BINARY, "--fleet", path("instance.json").string()}, kDomain, "pki", "agent"),
      path("lf-agent.log"));
  ChildProcess player(
      secure({LF_PLAY_PLAN_BINARY, path("instance.json").string(), path("solution.json").string()},
             kDomain, "pki", "player"),
      path("lf-play-plan.log"));
  const json summary = finish_sim(sim, path("summary.json"), 60s);
  EXPECT_EQ(summary["goals"]["reached"], 4) << summary.dump() << agent.log() << player.log();
  EXPECT_EQ(summary["run"]["command_timeouts"], 0) << summary.dump();
  EXPECT_EQ(summary["collision_events"], 0) << summary["collisions"].dump();
  EXPECT_NE(sim.log().find("secure as"), std::string::npos) << sim.log();
}

TEST_F(SecureFleet, AnAgentCertifiedByAnotherAuthorityIsNotLetIn) {
  constexpr int kDomain = 154;
  make_certificates("pki", {"player:player", "sim:sim"});
  make_certificates("rogue_pki", {"agent:agent"});  // the same names, another CA
  plan();
  ChildProcess sim = start_sim(kDomain, 8);
  ChildProcess agent(secure({LF_AGENT_BINARY, "--fleet", path("instance.json").string()}, kDomain,
                            "rogue_pki", "agent"),
                     path("lf-agent.log"));
  ChildProcess player(
      secure({LF_PLAY_PLAN_BINARY, path("instance.json").string(), path("solution.json").string()},
             kDomain, "pki", "player"),
      path("lf-play-plan.log"));
  // lf-sim waits for the fleet's agents, hears none and gives up naming the robots.
  const std::optional<int> exit_code = sim.wait_exit(60s);
  EXPECT_EQ(exit_code, std::optional<int>(3)) << sim.log();
  EXPECT_NE(sim.log().find("cf01"), std::string::npos) << sim.log();
  // Nor did the agent hear a pose, so it sent no command.
  EXPECT_EQ(agent.stop(), std::optional<int>(0)) << agent.log();
  EXPECT_NE(agent.log().find(": 0 poses, 0 commands"), std::string::npos) << agent.log();
}

}  // namespace
}  // namespace lf::test
