// lf-fleet, the product launcher: a short real fleet (4 multirotors, lf-missiond's lifelong goals)
// reaches goals that land in the database, stops in order (lf-missiond, lf-sim, lf-agent,
// lf-server) and exits 0; Ctrl-C stops a live board with the logs under it; a process that dies
// early is named; bad flags are named; and the launcher's log tails and /proc parsing. Domains
// 193-195, ports 17493-17495.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "launcher/fleet_proc_stat.hpp"
#include "launcher/log_tail.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/sqlite_count.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::vector<std::string> kProcesses = {"lf-server", "lf-agent", "lf-sim", "lf-missiond"};

// The pid lf-fleet gave for `name` in its "started NAME (pid N, log ...)" line; 0 if none.
pid_t started_pid(const std::string& output, const std::string& name) {
  const std::regex line("started " + name + " \\(pid ([0-9]+),");
  std::smatch match;
  return std::regex_search(output, match, line) ? static_cast<pid_t>(std::stoi(match[1])) : 0;
}

// Every process lf-fleet started is gone (a reused pid would run another program).
void expect_no_survivor(const std::string& output) {
  for (const std::string& name : kProcesses) {
    const pid_t pid = started_pid(output, name);
    ASSERT_GT(pid, 0) << name << " not started: " << output;
    const std::string cmdline = read_file(fs::path("/proc") / std::to_string(pid) / "cmdline");
    EXPECT_EQ(cmdline.find(name), std::string::npos) << name << " (pid " << pid << ") survived";
  }
}

// The "stopped NAME" lines come in the order lf-missiond, lf-sim, lf-agent, lf-server, each with
// exit 0.
void expect_stopped_in_order(const std::string& output) {
  std::size_t previous = 0;
  for (auto name = kProcesses.rbegin(); name != kProcesses.rend(); ++name) {
    const std::size_t at = output.find("stopped " + *name + " (exit 0)");
    ASSERT_NE(at, std::string::npos) << *name << ": " << output;
    EXPECT_GT(at, previous) << *name << " stopped out of order: " << output;
    previous = at;
  }
}

long long reached_in(const fs::path& db) {
  return sqlite_count(db, "SELECT COUNT(*) FROM goal_transitions WHERE to_state = 'reached'");
}

class LfFleet : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(dir_ / "fleet.json") << kFourCornerFleet; }
  std::vector<std::string> run_flags(const std::string& out, int domain, int port) const {
    return {"--fleet",   (dir_ / "fleet.json").string(),
            "--domain",  std::to_string(domain),
            "--port",    std::to_string(port),
            "--out",     (dir_ / out).string(),
            "--db",      (dir_ / out / "history.db").string(),
            "--rate-hz", "10"};
  }

  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

TEST_F(LfFleet, ShortRunReachesGoalsAndStopsInOrder) {
  std::vector<std::string> flags = run_flags("run", 193, 17493);
  flags.insert(flags.end(), {"--duration-s", "10", "--mode", "async"});
  const CliRun run = run_cli(LF_FLEET_BINARY, flags, dir_, 90);
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  EXPECT_NE(run.err.find("lf-fleet: measuring for 00:10"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("stopping (duration): lf-missiond, lf-sim, lf-agent, lf-server"),
            std::string::npos)
      << run.err;
  expect_stopped_in_order(run.err);
  expect_no_survivor(run.err);

  // The goals are in the history (read here with plain SQL); the summary's count comes from the
  // goal events up to the last poll, so the database, written until lf-missiond stops, has them
  // all and perhaps a few more.
  const long long reached = reached_in(dir_ / "run" / "history.db");
  EXPECT_GT(reached, 0) << "no goal reached in 10 s: " << run.out;
  const std::regex goals_line("goals: ([0-9]+) reached");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(run.out, match, goals_line)) << run.out;
  EXPECT_GT(std::stoll(match[1]), 0) << run.out;
  EXPECT_LE(std::stoll(match[1]), reached) << run.out;
  EXPECT_NE(run.out.find("stopped by duration"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("ground truth (lf-sim): closest robots"), std::string::npos) << run.out;
  for (const std::string& name : kProcesses) {
    EXPECT_NE(run.out.find(name + ": exit 0, log "), std::string::npos) << name << run.out;
    EXPECT_TRUE(fs::exists(dir_ / "run" / (name + ".log"))) << name;
  }
  EXPECT_NE(run.out.find("history goals --db "), std::string::npos) << run.out;
}

TEST_F(LfFleet, CtrlCStopsTheLiveBoardInOrder) {
  std::vector<std::string> arguments = {LF_FLEET_BINARY};
  for (const std::string& flag : run_flags("live", 194, 17494)) arguments.push_back(flag);
  arguments.insert(arguments.end(), {"--duration-s", "0", "--live", "--logs", "--mode", "sync"});
  ChildProcess fleet(arguments, dir_ / "fleet.log");
  ASSERT_TRUE(fleet.started());
  // The board, redrawn in place, counts the goals; Ctrl-C once one is reached.
  const std::regex reached("goals +([1-9][0-9]*) reached");
  const auto deadline = std::chrono::steady_clock::now() + 45s;
  while (!std::regex_search(fleet.log(), reached) && std::chrono::steady_clock::now() < deadline &&
         !fleet.wait_exit(200ms))
    std::this_thread::sleep_for(200ms);
  ASSERT_TRUE(std::regex_search(fleet.log(), reached)) << fleet.log();
  const std::string board = fleet.log();
  EXPECT_NE(board.find("\x1b[2K"), std::string::npos) << "not redrawn in place";
  EXPECT_NE(board.find("Ctrl-C stops the fleet"), std::string::npos) << board;
  EXPECT_NE(board.find("[lf-server] "), std::string::npos) << "no log under the board";
  ASSERT_EQ(::kill(fleet.pid(), SIGINT), 0);
  EXPECT_EQ(fleet.wait_exit(60s), std::optional<int>(0)) << fleet.log();
  const std::string output = fleet.log();
  expect_stopped_in_order(output);
  expect_no_survivor(output);
  EXPECT_NE(output.find("stopped by signal"), std::string::npos) << output;
  EXPECT_GT(reached_in(dir_ / "live" / "history.db"), 0);
}

TEST_F(LfFleet, AProcessThatDiesEarlyIsNamed) {
  std::vector<std::string> arguments = {LF_FLEET_BINARY};
  for (const std::string& flag : run_flags("dies", 195, 17495)) arguments.push_back(flag);
  arguments.insert(arguments.end(), {"--duration-s", "0"});
  ChildProcess fleet(arguments, dir_ / "fleet.log");
  ASSERT_TRUE(fleet.started());
  const auto deadline = std::chrono::steady_clock::now() + 45s;
  while (fleet.log().find("measuring until Ctrl-C") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline && !fleet.wait_exit(100ms))
    std::this_thread::sleep_for(100ms);
  ASSERT_NE(fleet.log().find("measuring until Ctrl-C"), std::string::npos) << fleet.log();
  const pid_t agent = started_pid(fleet.log(), "lf-agent");
  ASSERT_GT(agent, 0) << fleet.log();
  ASSERT_EQ(::kill(agent, SIGKILL), 0);  // as a crash would
  EXPECT_EQ(fleet.wait_exit(60s), std::optional<int>(3)) << fleet.log();
  const std::string output = fleet.log();
  EXPECT_NE(output.find("lf-fleet: lf-agent exited with code 137 (log "), std::string::npos)
      << output;
  EXPECT_NE(output.find("stopping (failure)"), std::string::npos) << output;
  EXPECT_NE(output.find("lf-agent: exit 137, exited before it was told to stop"), std::string::npos)
      << output;
  for (const char* other : {"lf-missiond", "lf-sim", "lf-server"})
    EXPECT_NE(output.find(std::string("stopped ") + other + " (exit 0)"), std::string::npos)
        << other << ": " << output;
  expect_no_survivor(output);
}

TEST_F(LfFleet, BadFlagsExitTwoNamingTheFlag) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--mode", "fast"}, "--mode"},
      {{"--rate-hz", "0"}, "--rate-hz"},
      {{"--duration-s", "-1"}, "--duration-s"},
      {{"--pedestrians", "-1"}, "--pedestrians"},
      {{"--fleet", (dir_ / "missing.json").string()}, "--fleet"},
      {{"--port", "70000"}, "--port"},
      {{"--domain", "300"}, "--domain"},
      {{"--live", "--quiet"}, "--live"},
      {{"--server-flag", "moving-margin"}, "--server-flag"},
      {{"--sim-flag", "--record"}, "--sim-flag"},
      {{"--missiond-flag", "target=walker"}, "--missiond-flag"},
      {{"--pedestrian-file", (dir_ / "missing.json").string()}, "--pedestrian-file"},
      {{"--robots", "4"}, "--robots"},       // lf-bench-fleet's, not lf-fleet's
      {{"--target", "walker"}, "--target"},  // lf-bench-fleet's too
      {{"--frobnicate"}, "--frobnicate"}};
  for (const auto& [flags, named] : cases) {
    const CliRun run = run_cli(LF_FLEET_BINARY, flags, dir_, 30);
    EXPECT_EQ(run.exit_code, 2) << flags.front() << ": " << run.err;
    EXPECT_EQ(run.first_error_line.rfind("lf-fleet: ", 0), 0u) << run.first_error_line;
    EXPECT_NE(run.first_error_line.find(named), std::string::npos)
        << flags.front() << ": " << run.first_error_line;
    EXPECT_EQ(run.out, "") << flags.front();
  }
  const CliRun help = run_cli(LF_FLEET_BINARY, {"--help"}, dir_, 30);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: lf-fleet"), std::string::npos);
  for (const char* flag : {"--pedestrian-file", "--sim-flag", "--missiond-flag"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
}

TEST(LogFollower, GivesCompleteNewLinesOnceAndTheLastLines) {
  ScratchDir scratch;
  const fs::path log = scratch.path() / "p.log";
  launcher::LogFollower follower("p", log);
  EXPECT_TRUE(follower.new_lines().empty());  // no file yet
  std::ofstream(log) << "one\n\ntwo\nthr";
  EXPECT_EQ(follower.new_lines(), (std::vector<std::string>{"one", "two"}));
  EXPECT_EQ(follower.newest(), "two");
  EXPECT_TRUE(follower.new_lines().empty());
  std::ofstream(log, std::ios::app) << "ee\nfour\n";
  EXPECT_EQ(follower.new_lines(), (std::vector<std::string>{"three", "four"}));
  EXPECT_EQ(launcher::last_lines(log, 2), (std::vector<std::string>{"three", "four"}));
  EXPECT_EQ(launcher::last_lines(log, 9).size(), 4u);
  EXPECT_TRUE(launcher::last_lines(scratch.path() / "none.log", 3).empty());
  EXPECT_EQ(launcher::clipped("abcdefgh", 6), "abc...");
  EXPECT_EQ(launcher::clipped("abc", 6), "abc");
}

TEST(FleetProcStat, ReadsCpuTicksPastACommandWithSpacesAndParentheses) {
  // proc(5): pid (comm) state ppid pgrp session tty tpgid flags minflt cminflt majflt cmajflt
  // utime stime ...
  const std::string stat =
      "4242 (lf (x) sim) S 1 4242 4242 0 -1 4194560 1200 0 3 0 250 75 0 0 20 0 9 0 123 456\n";
  EXPECT_EQ(launcher::parse_cpu_ticks(stat), 325u);
  EXPECT_EQ(launcher::parse_cpu_ticks("4242 (short) S 1 2"), std::nullopt);
  EXPECT_EQ(launcher::parse_cpu_ticks("no parenthesis at all"), std::nullopt);
  EXPECT_EQ(launcher::parse_cpu_ticks("1 (a) S 1 1 1 0 -1 0 0 0 0 0 x 5 0"), std::nullopt);
  // Our own process: a real line parses.
  EXPECT_TRUE(launcher::parse_cpu_ticks(read_file("/proc/self/stat")).has_value());
}

TEST(FleetProcStat, ReadsVmRss) {
  EXPECT_EQ(launcher::parse_vm_rss_kb("Name:\tlf-sim\nVmPeak:\t  9000 kB\nVmRSS:\t   8192 kB\n"),
            8192u);
  EXPECT_EQ(launcher::parse_vm_rss_kb("Name:\tzombie\nState:\tZ (zombie)\n"), std::nullopt);
  EXPECT_EQ(launcher::parse_vm_rss_kb("VmRSS:\tlots kB\n"), std::nullopt);
  EXPECT_GT(launcher::parse_vm_rss_kb(read_file("/proc/self/status")).value_or(0), 0u);
}

TEST(FleetProcStat, CpuPercentIsShareOfOneCore) {
  EXPECT_DOUBLE_EQ(launcher::cpu_percent(100, 150, 100, 1.0), 50.0);  // 0.5 s of CPU in 1 s
  EXPECT_DOUBLE_EQ(launcher::cpu_percent(0, 400, 100, 2.0), 200.0);   // two cores busy
  EXPECT_DOUBLE_EQ(launcher::cpu_percent(10, 10, 100, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(launcher::cpu_percent(10, 20, 100, 0.0), 0.0);  // no interval: no share
  EXPECT_DOUBLE_EQ(launcher::cpu_percent(20, 10, 100, 1.0), 0.0);  // a counter never runs back
}

}  // namespace
}  // namespace lf::test
