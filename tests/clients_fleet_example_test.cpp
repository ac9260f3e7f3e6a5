// lf-allocator-example end to end: against lf-server with simulated robots (the real lf-agent and
// lf-sim on DDS domain 221) it gets every goal reached; without robots, or with bad flags, it
// fails with a clear message and exit code 3 or 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "clients/fleet_client.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kRobotDomain = 221;  // lf-agent and lf-sim publish here
constexpr int kQuietDomain = 223;  // nothing publishes here: robots never appear
constexpr unsigned short kRobotPort = 17391;

const char* kFleet = R"({
  "workspace": {"min": [0, 0, 0], "max": [4, 4, 2]},
  "obstacles": [],
  "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2,
  "agents": [
    {"id": "cf01", "start": [0.5, 0.5, 1.0], "goal": [0.5, 0.5, 1.0]},
    {"id": "cf02", "start": [3.5, 0.5, 1.0], "goal": [3.5, 0.5, 1.0]},
    {"id": "cf03", "start": [2.0, 3.5, 1.0], "goal": [2.0, 3.5, 1.0]}
  ]
})";

class AllocatorExample : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(path("fleet.json")) << kFleet; }
  void TearDown() override { processes_.clear(); }
  fs::path path(const std::string& name) const { return dir_ / name; }

  ChildProcess& start(const std::vector<std::string>& args, const std::string& log) {
    processes_.push_back(std::make_unique<ChildProcess>(args, path(log)));
    EXPECT_TRUE(processes_.back()->started()) << args[0];
    return *processes_.back();
  }

  // Starts lf-server (port 0: any) and returns its port once it listens.
  unsigned short start_server(unsigned short port, int domain) {
    ChildProcess& server =
        start({LF_SERVER_BINARY, "--fleet", path("fleet.json").string(), "--listen",
               std::string("127.0.0.1:").append(std::to_string(port)), "--db",
               path("missions.db").string(), "--domain", std::to_string(domain), "--rate-hz", "10"},
              "lf-server.log");
    const std::regex listening("listening on [0-9.]+:([0-9]+),");
    for (const auto deadline = Clock::now() + 10s; Clock::now() < deadline;) {
      std::smatch match;
      const std::string log = server.log();
      if (std::regex_search(log, match, listening)) return std::stoi(match[1].str());
      std::this_thread::sleep_for(20ms);
    }
    ADD_FAILURE() << "lf-server did not start: " << server.log();
    return 0;
  }

  CliRun example(std::vector<std::string> args, unsigned short port) {
    args.insert(args.begin(), {"--server", std::string("127.0.0.1:").append(std::to_string(port))});
    return run_cli(LF_ALLOCATOR_EXAMPLE_BINARY, args, dir_, 90);
  }

  ScratchDir scratch_;  // first: removed after the processes that write into it
  const fs::path dir_ = scratch_.path();
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

TEST_F(AllocatorExample, SimulatedRobotsReachEveryGoal) {
  const unsigned short port = start_server(kRobotPort, kRobotDomain);
  start({LF_AGENT_BINARY, "--fleet", path("fleet.json").string(), "--domain",
         std::to_string(kRobotDomain)},
        "lf-agent.log");
  start({LF_SIM_BINARY, path("fleet.json").string(), "--domain", std::to_string(kRobotDomain),
         "--duration-s", "120"},
        "lf-sim.log");

  const CliRun run = example({"--wait-s", "20", "--timeout-s", "60"}, port);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err << processes_[0]->log();
  EXPECT_NE(run.out.find("connected to lf-server"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("all 3 goals reached"), std::string::npos) << run.out;
  for (const std::string robot : {"cf01", "cf02", "cf03"}) {
    EXPECT_TRUE(
        std::regex_search(run.out, std::regex("goal [0-9]+ of " + robot + ": active -> reached")))
        << robot << "\n"
        << run.out;
  }
  // Each robot now is where the next one started: cf01 -> cf02's place -> cf03's -> cf01's.
  clients::ClientOptions options;
  options.port = port;
  clients::FleetClient client(options);
  const clients::FleetSnapshot state = client.get_state();
  const std::map<std::string, Eigen::Vector3d> expected{
      {"cf01", {3.5, 0.5, 1.0}}, {"cf02", {2.0, 3.5, 1.0}}, {"cf03", {0.5, 0.5, 1.0}}};
  for (const auto& [id, place] : expected) {
    const auto* robot = state.robot(id);
    ASSERT_NE(robot, nullptr) << id;
    EXPECT_LT((robot->position - place).norm(), 0.2) << id << " at " << robot->position.transpose();
  }
}

TEST_F(AllocatorExample, WithoutRobotsOrWithBadFlagsItSaysWhatIsWrong) {
  const unsigned short port = start_server(0, kQuietDomain);
  const CliRun no_robots = example({"--robots", "2", "--wait-s", "0.5"}, port);
  EXPECT_EQ(no_robots.exit_code, 3) << no_robots.out << no_robots.err;
  EXPECT_NE(no_robots.out.find("connected to lf-server"), std::string::npos) << no_robots.out;
  EXPECT_NE(no_robots.err.find("lf-allocator-example: robot cf01 reported no state within 0.5 s"),
            std::string::npos)
      << no_robots.err;

  const CliRun unknown = example({"--robots", "cf01,cf09"}, port);
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("--robots: no robot 'cf09' in the fleet"), std::string::npos)
      << unknown.err;

  const CliRun bad_server = run_cli(LF_ALLOCATOR_EXAMPLE_BINARY, {"--server", "nowhere"}, dir_, 30);
  EXPECT_EQ(bad_server.exit_code, 2);
  EXPECT_NE(bad_server.err.find("--server: expected HOST:PORT"), std::string::npos)
      << bad_server.err;

  processes_.clear();  // the server stops: nothing listens on its port any more
  const CliRun unreachable = example({}, port);
  EXPECT_EQ(unreachable.exit_code, 3);
  EXPECT_NE(unreachable.err.find("is lf-server running at 127.0.0.1:"), std::string::npos)
      << unreachable.err;
}

}  // namespace
}  // namespace lf::test
