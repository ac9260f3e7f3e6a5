// End-to-end tests of lfctl, the operator CLI: the real lfctl binary against a real lf-server
// (two multirotors), checking output, --json and the exit codes 0, 1, 2 and 3.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/stalled_listener.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kServer = "127.0.0.1:17290";

struct Outcome {
  int code = -1;
  std::string out;
  std::string err;
};

// Runs lfctl with `args` to completion, its stdout and stderr captured in files under `dir`.
Outcome run_lfctl(const fs::path& dir, const std::vector<std::string>& args) {
  std::vector<std::string> words{LFCTL_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const fs::path out = dir / "lfctl.out";
  const fs::path err = dir / "lfctl.err";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  Outcome run;
  if (error != 0) return run;
  int status = 0;
  waitpid(pid, &status, 0);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = lf::test::read_file(out);
  run.err = lf::test::read_file(err);
  return run;
}

Outcome lfctl(const fs::path& dir, std::vector<std::string> args) {
  args.insert(args.begin(), {"--server", kServer});
  return run_lfctl(dir, args);
}

const char* const kFleet = lf::test::kTwoMultirotorFleet;

class LfctlTest : public ::testing::Test {
 protected:
  void TearDown() override { server_.reset(); }

  // Starts lf-server and waits (at most 10 s) until lfctl status succeeds.
  void start_server() {
    std::ofstream(dir_ / "fleet.json") << kFleet;
    server_ = std::make_unique<lf::test::ChildProcess>(
        std::vector<std::string>{LF_SERVER_BINARY, "--fleet", (dir_ / "fleet.json").string(),
                                 "--listen", kServer, "--db", (dir_ / "m.db").string(), "--domain",
                                 "210"},
        dir_ / "server.log");
    ASSERT_TRUE(server_->started());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (lfctl(dir_, {"status"}).code != 0) {
      ASSERT_LT(std::chrono::steady_clock::now(), deadline) << server_->log();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  lf::test::ScratchDir scratch_;  // first: removed after the processes that write into it
  const fs::path dir_ = scratch_.path();
  std::unique_ptr<lf::test::ChildProcess> server_;
};

TEST_F(LfctlTest, CommandsAgainstARealServer) {
  ASSERT_NO_FATAL_FAILURE(start_server());

  const Outcome status = lfctl(dir_, {"status"});
  EXPECT_EQ(status.code, 0);
  EXPECT_NE(status.out.find("cf01"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("cf02"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("planner:"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("radius"), std::string::npos) << status.out;  // each robot's own

  const Outcome json_status = lfctl(dir_, {"--json", "status"});
  EXPECT_EQ(json_status.code, 0);
  const json state = json::parse(json_status.out);
  ASSERT_EQ(state.at("robots").size(), 2u);
  EXPECT_EQ(state["robots"][0]["robot"], "cf01");

  const Outcome goal = lfctl(dir_, {"--json", "goal", "set", "cf01", "2", "2", "1"});
  ASSERT_EQ(goal.code, 0) << goal.err;
  const std::int64_t goal_id = json::parse(goal.out)["goals"][0]["goal_id"].get<std::int64_t>();
  EXPECT_GT(goal_id, 0);
  const Outcome goal_text = lfctl(dir_, {"goal", "set", "cf02", "1", "3", "1"});
  EXPECT_EQ(goal_text.code, 0) << goal_text.err;
  EXPECT_NE(goal_text.out.find(std::to_string(goal_id + 1)), std::string::npos) << goal_text.out;

  const Outcome unknown = lfctl(dir_, {"goal", "set", "cf09", "2", "2", "1"});
  EXPECT_EQ(unknown.code, 1);
  EXPECT_NE(unknown.err.find("lfctl: unknown_robot:"), std::string::npos) << unknown.err;

  EXPECT_EQ(lfctl(dir_, {"obstacle", "add", "ball", "sphere", "2", "2", "1.5", "0.3", "--velocity",
                         "0.1", "0", "0", "--ttl-ms", "60000"})
                .code,
            0);
  EXPECT_EQ(lfctl(dir_, {"obstacle", "add", "crate", "box", "3", "3", "0", "3.2", "3.2", "1"}).code,
            0);
  const Outcome listed = lfctl(dir_, {"obstacle", "list"});
  EXPECT_EQ(listed.code, 0);
  EXPECT_NE(listed.out.find("ball"), std::string::npos) << listed.out;
  EXPECT_NE(listed.out.find("crate"), std::string::npos) << listed.out;
  const Outcome removed = lfctl(dir_, {"obstacle", "remove", "ball", "ghost"});
  EXPECT_EQ(removed.code, 0);
  EXPECT_NE(removed.out.find("unknown: (ghost)"), std::string::npos) << removed.out;
  const Outcome after = lfctl(dir_, {"obstacle", "list"});
  EXPECT_EQ(after.out.find("ball"), std::string::npos) << after.out;
  EXPECT_NE(after.out.find("crate"), std::string::npos) << after.out;

  // The server records history in batches: wait (at most 5 s) for the goal to be stored.
  json page;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  do {
    const Outcome history = lfctl(dir_, {"--json", "history", "goals", "--robot", "cf01"});
    ASSERT_EQ(history.code, 0) << history.err;
    page = json::parse(history.out);
    ASSERT_TRUE(page.contains("items")) << history.out;
    if (!page["items"].empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  } while (std::chrono::steady_clock::now() < deadline);
  EXPECT_EQ(page["items"].size(), 1u) << page.dump();

  const Outcome cancelled = lfctl(dir_, {"goal", "cancel", "--id", std::to_string(goal_id)});
  EXPECT_EQ(cancelled.code, 0) << cancelled.err;
  EXPECT_EQ(lfctl(dir_, {"planner", "set", "--rate-hz", "4"}).code, 0);
  const Outcome loop =
      lfctl(dir_, {"--json", "planner", "set", "--commit-ahead", "0.3", "--robot-margin", "0.1"});
  ASSERT_EQ(loop.code, 0) << loop.err;
  const json changed = json::parse(loop.out);
  EXPECT_DOUBLE_EQ(changed["commit_ahead_s"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(changed["robot_margin"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(changed["rate_hz"].get<double>(), 4.0);  // kept
  const Outcome shown = lfctl(dir_, {"planner"});
  EXPECT_NE(shown.out.find("robot_margin: 0.10"), std::string::npos) << shown.out;
  EXPECT_EQ(shown.out.find("evasion"), std::string::npos) << shown.out;  // gone (issue 26)
  const Outcome reflex = lfctl(dir_, {"planner", "set", "--evasion", "off"});
  EXPECT_EQ(reflex.code, 2);
  EXPECT_NE(reflex.err.find("unknown flag '--evasion'"), std::string::npos) << reflex.err;
  const Outcome wrong = lfctl(dir_, {"planner", "set", "--robot-margin", "2"});
  EXPECT_NE(wrong.code, 0);
  EXPECT_NE(wrong.err.find("robot_margin"), std::string::npos) << wrong.err;
  // Longer than the period (250 ms at 4 Hz): the server's error, on one line.
  const Outcome too_long = lfctl(dir_, {"planner", "set", "--time-limit-ms", "5000"});
  EXPECT_EQ(too_long.code, 1);
  EXPECT_EQ(too_long.err,
            "lfctl: invalid_argument: time_limit_ms: 5000 ms is longer than the period of 250 ms "
            "at 4 Hz (at most the period, or 0: automatic)\n");
  EXPECT_EQ(lfctl(dir_, {"pause"}).code, 0);
  EXPECT_EQ(lfctl(dir_, {"resume"}).code, 0);
  const Outcome watch = lfctl(dir_, {"watch", "--count", "2", "--interval-s", "0.1"});
  EXPECT_EQ(watch.code, 0);
  EXPECT_NE(watch.out.find("\x1b[2J"), std::string::npos);
}

TEST_F(LfctlTest, BadCommandLineExitsTwo) {
  const Outcome bad = lfctl(dir_, {"fly"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("see 'lfctl --help'"), std::string::npos) << bad.err;
  EXPECT_EQ(lfctl(dir_, {"goal", "set", "cf01", "1", "x", "1"}).code, 2);
  EXPECT_EQ(lfctl(dir_, {"obstacle", "add", "o1", "cone"}).code, 2);
  const Outcome help = lfctl(dir_, {"goal", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("goal set"), std::string::npos) << help.out;
}

TEST_F(LfctlTest, UnreachableServerExitsThree) {
  const Outcome run = run_lfctl(dir_, {"--server", "127.0.0.1:17299", "status"});
  EXPECT_EQ(run.code, 3);
  EXPECT_NE(run.err.find("lfctl: cannot reach lf-server at 127.0.0.1:17299"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("is lf-server running? check --server"), std::string::npos) << run.err;
}

// A server address that never answers (a listener whose accept queue is full, as a blackholed
// address behaves) fails after --timeout instead of the kernel's minutes of SYN retries.
TEST_F(LfctlTest, ServerThatNeverAnswersTimesOut) {
  const lf::test::StalledListener listener;
  ASSERT_TRUE(listener.full()) << "could not fill the listener's accept queue";
  const std::string where = "127.0.0.1:" + std::to_string(listener.port());
  const auto start = std::chrono::steady_clock::now();
  const Outcome run = run_lfctl(dir_, {"--server", where, "--timeout", "0.5", "status"});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(2000));
  EXPECT_EQ(run.code, 3) << run.err;
  EXPECT_EQ(run.err, "lfctl: cannot reach lf-server at " + where +
                         ": no answer within 500 ms (is lf-server running? check --server)\n");
}

TEST_F(LfctlTest, ServerThatNeverRepliesTimesOutAfterTheTimeoutToo) {
  // Listening but never reading: the kernel completes the connect, no reply ever comes.
  const lf::clients::UniqueFd listener(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  const auto address = lf::test::bind_to_loopback(listener.get());
  ASSERT_TRUE(address && ::listen(listener.get(), 4) == 0);
  const std::string where = "127.0.0.1:" + std::to_string(ntohs(address->sin_port));
  const auto start = std::chrono::steady_clock::now();
  const Outcome run = run_lfctl(dir_, {"--server", where, "--timeout", "0.5", "status"});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(3000));
  EXPECT_EQ(run.code, 3) << run.err;
  EXPECT_NE(run.err.find("no reply came within 0.5 s"), std::string::npos) << run.err;
}

TEST_F(LfctlTest, TimeoutMustBeAPositiveNumberOfSeconds) {
  for (const char* value : {"0", "-1", "soon", "7200"}) {
    const Outcome run = run_lfctl(dir_, {"--timeout", value, "status"});
    EXPECT_EQ(run.code, 2) << value;
    EXPECT_EQ(run.err.rfind("lfctl: --timeout: ", 0), 0u) << run.err;
  }
}

}  // namespace
