// lfctl's offline history (`lfctl history KIND --db FILE`) against the real lf-server: the same
// pages, filters, paging and errors as the online `lfctl history`, read from the SQLite file
// read-only, also once the server is gone. Port 17296, domain 216.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "clients/line_client.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

constexpr int kPort = 17296;
constexpr int kDomain = 216;

const char* const kFleet = lf::test::kTwoMultirotorFleet;

class LfctlHistory : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(dir_ / "fleet.json") << kFleet; }

  std::unique_ptr<ChildProcess> start_server() {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{LF_SERVER_BINARY, "--fleet", (dir_ / "fleet.json").string(),
                                 "--listen", "127.0.0.1:" + std::to_string(kPort), "--db",
                                 db().string(), "--domain", std::to_string(kDomain)},
        dir_ / "lf-server.log");
  }
  fs::path db() const { return dir_ / "missions.db"; }
  CliRun online(std::vector<std::string> args) {
    args.insert(args.begin(), {"--server", "127.0.0.1:" + std::to_string(kPort)});
    return run_cli(LFCTL_BINARY, args, dir_, 30);
  }
  CliRun offline(std::vector<std::string> args) {
    args.insert(args.end(), {"--db", db().string()});
    return run_cli(LFCTL_BINARY, args, dir_, 30);
  }

  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

// Goals superseded and cancelled, so the history has several states and two robots.
void make_history(clients::LineClient& client) {
  for (int round = 0; round < 3; ++round) {
    const double x = 1.0 + 0.5 * round;
    const json goals = {{{"robot", "cf01"}, {"position", {x, 1.0, 1.0}}},
                        {{"robot", "cf02"}, {"position", {x, 3.0, 1.0}}}};
    ASSERT_EQ(client.request({{"type", "set_goals"}, {"goals", goals}})["ok"], true);
  }
  ASSERT_EQ(client.request({{"type", "cancel_goals"}, {"robots", {"cf02"}}})["ok"], true);
}

std::string file_bytes(const fs::path& file) {
  return read_file(file);
}

TEST_F(LfctlHistory, OfflinePagesEqualTheServersAndNeedNoServer) {
  auto server = start_server();
  clients::LineClient client("127.0.0.1", kPort, 10s);
  ASSERT_TRUE(client.connected()) << server->log();
  make_history(client);
  std::this_thread::sleep_for(500ms);  // the store's writer commits every 100 ms

  const std::vector<std::vector<std::string>> queries = {{"history", "goals"},
                                                         {"history", "goals", "--robot", "cf01"},
                                                         {"history", "goals", "--limit", "2"},
                                                         {"history", "events"},
                                                         {"history", "plans", "--limit", "5"}};
  for (const auto& query : queries) {
    const CliRun expected = online(query);
    const CliRun got = offline(query);
    ASSERT_EQ(expected.exit_code, 0) << expected.err;
    EXPECT_EQ(got.exit_code, 0) << got.err;
    EXPECT_EQ(got.out, expected.out) << query[1];
  }
  // --json gives the server's result JSON, item for item.
  std::vector<std::string> as_json = {"--json", "history", "goals"};
  const CliRun expected = online(as_json);
  const CliRun got = offline(as_json);
  ASSERT_EQ(got.exit_code, 0) << got.err;
  const json page = json::parse(got.out);
  EXPECT_EQ(page, json::parse(expected.out));
  ASSERT_EQ(page["items"].size(), 6u);                // 3 rounds x 2 robots
  EXPECT_EQ(page["items"][0]["state"], "cancelled");  // superseded by the next round
  EXPECT_EQ(page["items"][0]["reason"].get<std::string>().rfind("superseded", 0), 0u);
  EXPECT_EQ(page["items"][5]["state"], "cancelled");  // cf02's last, cancelled by request
  EXPECT_EQ(page["items"][4]["state"], "active");     // cf01's last
  EXPECT_TRUE(page["next_cursor"].is_null());

  // Paging: the cursor of the offline page leads to the rest, without overlap.
  const json first = json::parse(offline({"--json", "history", "goals", "--limit", "4"}).out);
  ASSERT_EQ(first["items"].size(), 4u);
  ASSERT_TRUE(first["next_cursor"].is_string());
  const json rest = json::parse(offline({"--json", "history", "goals", "--limit", "4", "--cursor",
                                         first["next_cursor"].get<std::string>()})
                                    .out);
  ASSERT_EQ(rest["items"].size(), 2u);
  EXPECT_EQ(rest["items"][0]["goal_id"], page["items"][4]["goal_id"]);

  // The server's checks, with its messages: a bad limit, a cursor of another query.
  const CliRun bad_limit_online = online({"history", "goals", "--limit", "5000"});
  const CliRun bad_limit = offline({"history", "goals", "--limit", "5000"});
  EXPECT_EQ(bad_limit.exit_code, 1);
  EXPECT_EQ(bad_limit.first_error_line, bad_limit_online.first_error_line);
  EXPECT_NE(bad_limit.first_error_line.find("limit: must be in [1, 1000]"), std::string::npos);
  const CliRun foreign =
      offline({"history", "events", "--cursor", first["next_cursor"].get<std::string>()});
  EXPECT_EQ(foreign.exit_code, 1);
  EXPECT_NE(foreign.first_error_line.find("not_found: cursor"), std::string::npos) << foreign.err;

  // Without the server, the file still answers, and reading it changes nothing in it.
  ASSERT_EQ(server->stop(), 0) << server->log();
  const std::string before = file_bytes(db());
  const CliRun after_stop = offline({"history", "goals", "--robot", "cf02"});
  EXPECT_EQ(after_stop.exit_code, 0) << after_stop.err;
  EXPECT_NE(after_stop.out.find("cf02"), std::string::npos);
  EXPECT_EQ(after_stop.out.find("cf01"), std::string::npos);
  EXPECT_EQ(file_bytes(db()), before);
}

TEST_F(LfctlHistory, MissingOrForeignFilesAndBadFlags) {
  const CliRun missing =
      run_cli(LFCTL_BINARY, {"history", "goals", "--db", (dir_ / "none.db").string()}, dir_, 30);
  EXPECT_EQ(missing.exit_code, 2);  // a file named on the command line that is not there
  EXPECT_NE(missing.first_error_line.find("--db: no file"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "none.db"));  // never created

  std::ofstream(dir_ / "text.db") << "not a database at all, just some text that is long enough";
  const CliRun foreign =
      run_cli(LFCTL_BINARY, {"history", "goals", "--db", (dir_ / "text.db").string()}, dir_, 30);
  EXPECT_EQ(foreign.exit_code, 3);
  EXPECT_NE(foreign.first_error_line.find("--db:"), std::string::npos) << foreign.err;

  const CliRun no_value = run_cli(LFCTL_BINARY, {"history", "goals", "--db"}, dir_, 30);
  EXPECT_EQ(no_value.exit_code, 2);
  EXPECT_NE(no_value.first_error_line.find("--db"), std::string::npos) << no_value.err;
}

}  // namespace
}  // namespace lf::test
