// The TCP API against the real lf-server binary with a token file (issue 25): syntax errors quote
// no token, set_planner keeps the time limit within the period and refuses the reflex's removed
// field, and token guessing pauses.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "clients/line_client.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/server_process.hpp"

namespace lf::test {
namespace {

using clients::LineClient;
using nlohmann::json;

// Domains 230-232 belong to this file (each test its own: ctest runs them in parallel).
constexpr int kFirstDomain = 230;
constexpr const char* kViewer = "viewer-token-5e1f0c9a";
constexpr const char* kOperator = "operator-token-3a7c9e1b";

class ServerApiIntegration : public ::testing::Test {
 protected:
  void start(int domain, const std::vector<std::string>& extra = {}) {
    std::ofstream(scratch_.path() / "tokens.json")
        << R"({"tokens": [{"name": "dashboard", "token": ")" << kViewer
        << R"(", "role": "viewer"}, {"name": "ops", "token": ")" << kOperator
        << R"(", "role": "operator"}]})";
    std::vector<std::string> flags{"--tokens", (scratch_.path() / "tokens.json").string()};
    flags.insert(flags.end(), extra.begin(), extra.end());
    server_ = std::make_unique<ServerProcess>(scratch_.path(), kTwoMultirotorFleet, domain, flags);
    ASSERT_TRUE(server_->port()) << server_->log();
  }
  std::unique_ptr<LineClient> connect() const {
    auto client = std::make_unique<LineClient>("127.0.0.1", *server_->port());
    EXPECT_TRUE(client->connected()) << client->connect_error();
    return client;
  }
  static json hello(LineClient& client, const std::string& token) {
    return client.request(json{{"type", "hello"}, {"protocol", 1}, {"token", token}});
  }
  static std::string code(const json& reply) {
    return reply.contains("error") ? reply["error"].value("code", "") : "";
  }

  ScratchDir scratch_;  // first: removed after the server that writes into it
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(ServerApiIntegration, AnUnterminatedTokenIsNotEchoed) {
  ASSERT_NO_FATAL_FAILURE(start(kFirstDomain));
  auto client = connect();
  const std::string secret = "bar-operator-3a7c9e1b5d2f4a80";
  client->send_raw(R"({"type":"get_state","id":1,"token":")" + secret + "\n");
  const std::optional<std::string> reply = client->read_line();
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->find("bar-operator"), std::string::npos) << *reply;
  const json error = json::parse(*reply);
  EXPECT_EQ(code(error), "invalid_argument") << *reply;
  EXPECT_TRUE(error["error"]["message"].get<std::string>().starts_with(
      "line is not valid JSON: parse error at line 1, column "))
      << *reply;
  EXPECT_EQ(hello(*client, kViewer)["ok"], true);  // the connection goes on
  EXPECT_EQ(server_->log().find("bar-operator"), std::string::npos) << server_->log();
}

TEST_F(ServerApiIntegration, SetPlannerKeepsTheTimeLimitWithinThePeriod) {
  ASSERT_NO_FATAL_FAILURE(start(kFirstDomain + 1));
  auto client = connect();
  ASSERT_EQ(hello(*client, kOperator)["ok"], true);
  auto set = [&](json fields) {
    fields["type"] = "set_planner";
    return client->request(fields);
  };
  // 10 Hz: a period of 100 ms.
  const json too_long = set({{"id", 510}, {"time_limit_ms", 5000}});
  EXPECT_EQ(code(too_long), "invalid_argument") << too_long;
  EXPECT_EQ(too_long["error"]["field"], "time_limit_ms");
  EXPECT_EQ(too_long["error"]["message"],
            "time_limit_ms: 5000 ms is longer than the period of 100 ms at 10 Hz (at most the "
            "period, or 0: automatic)");
  const json state = client->request(json{{"type", "get_state"}});
  EXPECT_EQ(state["result"]["planner"]["time_limit_ms"], 0) << state;  // nothing changed
  EXPECT_EQ(set({{"time_limit_ms", 100}})["ok"], true);
  // 25 Hz would leave 40 ms for a 100 ms limit: the rate is named.
  const json too_fast = set({{"rate_hz", 25}});
  EXPECT_EQ(code(too_fast), "invalid_argument") << too_fast;
  EXPECT_EQ(too_fast["error"]["field"], "rate_hz");
  EXPECT_EQ(too_fast["error"]["message"],
            "rate_hz: 25 Hz leaves a period of 40 ms, shorter than the time limit of 100 ms "
            "(lower time_limit_ms too, or set it to 0: automatic)");
  const json both = set({{"rate_hz", 25}, {"time_limit_ms", 40}});
  EXPECT_EQ(both["result"]["rate_hz"], 25.0) << both;
  EXPECT_EQ(both["result"]["time_limit_ms"], 40);
  const json automatic = set({{"rate_hz", 50}, {"time_limit_ms", 0}});
  EXPECT_EQ(automatic["ok"], true) << automatic;
  // The reflex between replans is gone (issue 26): a client that still switches it is told so
  // on one line naming the field, and nothing changes.
  const json reflex = set({{"id", 512}, {"evasion", false}, {"rate_hz", 10}});
  EXPECT_EQ(code(reflex), "invalid_argument") << reflex;
  EXPECT_EQ(reflex["id"], 512);
  EXPECT_EQ(reflex["error"]["field"], "evasion");
  EXPECT_EQ(reflex["error"]["message"],
            "evasion: unknown field (expected type, id, token, rate_hz, trigger, goal_mode, "
            "time_limit_ms, commit_ahead_s, robot_margin)");
  const json planner = client->request(json{{"type", "get_state"}})["result"]["planner"];
  EXPECT_EQ(planner["rate_hz"], 50.0) << planner;
  EXPECT_FALSE(planner.contains("evasion")) << planner;
  EXPECT_FALSE(planner["statistics"].contains("evasions")) << planner;
}

// --token-pause 2: five wrong tokens pause a connection, twenty an address; then right ones work.
TEST_F(ServerApiIntegration, GuessingTokensIsRateLimited) {
  ASSERT_NO_FATAL_FAILURE(start(kFirstDomain + 2, {"--token-pause", "2"}));
  auto first = connect();
  for (int i = 0; i < 5; ++i) {
    const json guess = hello(*first, "guess-" + std::to_string(i));
    EXPECT_EQ(code(guess), "unauthorized") << guess;
  }
  const json paused = hello(*first, kViewer);  // right, but during the pause
  EXPECT_EQ(code(paused), "rate_limited") << paused;
  EXPECT_EQ(paused["error"]["field"], "token");
  EXPECT_EQ(paused["error"]["message"].get<std::string>().find(kViewer), std::string::npos);
  std::vector<std::unique_ptr<LineClient>> others;
  for (int connection = 0; connection < 3; ++connection) {  // failures 6 to 20 of the address
    others.push_back(connect());
    for (int i = 0; i < 5; ++i) EXPECT_EQ(code(hello(*others.back(), "guess")), "unauthorized");
  }
  auto fresh = connect();
  const json address_paused = hello(*fresh, kViewer);
  EXPECT_EQ(code(address_paused), "rate_limited") << address_paused;
  EXPECT_NE(address_paused["error"]["message"].get<std::string>().find("127.0.0.1"),
            std::string::npos)
      << address_paused;
  const std::string log = server_->log();  // a line per pause, and never a token
  EXPECT_NE(log.find("token checks for 127.0.0.1:"), std::string::npos) << log;
  EXPECT_EQ(log.find("guess"), std::string::npos) << log;
  EXPECT_EQ(log.find(kViewer), std::string::npos) << log;
  std::this_thread::sleep_for(std::chrono::milliseconds(2100));
  EXPECT_EQ(hello(*fresh, kViewer)["ok"], true);
  EXPECT_EQ(hello(*first, kViewer)["ok"], true);
}

}  // namespace
}  // namespace lf::test
