// lf-history-server's server (server/history_server.hpp) over a recorded history, through the real
// TCP API: hello says what span the history holds, get_history answers as lf-server's does (each
// goal with when it became active), tokens and roles hold, and every request that would change
// or follow a fleet is refused as read-only.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "clients/line_client.hpp"
#include "fleet_api/api_access.hpp"
#include "server/history_server.hpp"
#include "storage/mission_store.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::server {
namespace {

using nlohmann::json;

constexpr const char* kTokens = R"({"tokens": [
  {"name": "wall", "token": "viewer-token-0001", "role": "viewer"},
  {"name": "ops", "token": "operator-token-01", "role": "operator"}]})";

void record(const std::filesystem::path& file) {
  storage::MissionStore store({.path = file});
  const auto goal = [](storage::GoalState state, storage::TimeMs updated) {
    return storage::GoalRecord{.goal_id = "7",
                               .robot = "cf01",
                               .position = {1, 2, 1},
                               .state = state,
                               .created_ms = 1000,
                               .updated_ms = updated,
                               .reason = ""};
  };
  store.save_goal(goal(storage::GoalState::queued, 1000));
  store.save_goal(goal(storage::GoalState::active, 1400));
  store.save_goal(goal(storage::GoalState::reached, 5000));
  store.flush();
}

class HistoryServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    record(dir_.file("m.db"));
    HistoryServerOptions options;
    options.database = dir_.file("m.db");
    options.listen = std::make_pair(std::string("127.0.0.1"), static_cast<unsigned short>(0));
    options.access = api::AccessControl(api::parse_token_config(kTokens));
    server_ = std::make_unique<HistoryServer>(options);
    runner_ = std::thread([this] { server_->run(); });
  }
  void TearDown() override {
    server_->stop();
    runner_.join();
  }
  std::unique_ptr<clients::LineClient> client() {
    return std::make_unique<clients::LineClient>("127.0.0.1", *server_->tcp_port(),
                                                 std::chrono::seconds(5));
  }

  test::ScratchDir dir_;
  std::unique_ptr<HistoryServer> server_;
  std::thread runner_;
};

TEST_F(HistoryServerTest, AViewerReadsTheHistoryAndItsSpan) {
  auto viewer = client();
  const json hello =
      viewer->request({{"type", "hello"}, {"protocol", 1}, {"token", "viewer-token-0001"}});
  ASSERT_TRUE(hello["ok"]) << hello;
  EXPECT_EQ(hello["result"]["server"], "lf-history-server");
  EXPECT_EQ(hello["result"]["role"], "viewer");
  EXPECT_EQ(hello["result"]["history"]["read_only"], true);
  EXPECT_EQ(hello["result"]["history"]["first_ms"], 1000);
  EXPECT_EQ(hello["result"]["history"]["last_ms"], 5000);
  const json goals = viewer->request({{"type", "get_history"}, {"kind", "goals"}});
  ASSERT_TRUE(goals["ok"]) << goals;
  ASSERT_EQ(goals["result"]["items"].size(), 1u);
  EXPECT_EQ(goals["result"]["items"][0]["started_ms"], 1400);
  EXPECT_EQ(goals["result"]["items"][0]["state"], "reached");
  const json cursor =
      viewer->request({{"type", "get_history"}, {"kind", "goals"}, {"cursor", "plans/a/1/1"}});
  EXPECT_EQ(cursor["error"]["code"], "not_found") << cursor;
}

TEST_F(HistoryServerTest, WithoutATokenNothingIsAnswered) {
  const json hello = client()->request({{"type", "hello"}, {"protocol", 1}});
  EXPECT_EQ(hello["error"]["code"], "unauthorized") << hello;
  const json history = client()->request(
      {{"type", "get_history"}, {"kind", "plans"}, {"token", "not-a-token-at-all"}});
  EXPECT_EQ(history["error"]["code"], "unauthorized") << history;
}

TEST_F(HistoryServerTest, EvenAnOperatorCannotChangeOrFollowAFleetHere) {
  auto operator_client = client();
  ASSERT_TRUE(operator_client->request(
      {{"type", "hello"}, {"protocol", 1}, {"token", "operator-token-01"}})["ok"]);
  for (const json& request :
       {json{{"type", "set_goals"}, {"goals", {{{"robot", "cf01"}, {"position", {1, 1, 1}}}}}},
        json{{"type", "pause"}}, json{{"type", "get_state"}},
        json{{"type", "subscribe"}, {"streams", {{{"stream", "plans"}}}}}}) {
    const json reply = operator_client->request(request);
    EXPECT_EQ(reply["error"]["code"], "conflict") << reply;
    EXPECT_NE(reply["error"]["message"].get<std::string>().find("read-only"), std::string::npos);
  }
  // Refusals leave the connection working.
  EXPECT_TRUE(operator_client->request({{"type", "get_history"}, {"kind", "goals"}})["ok"]);
}

TEST(HistoryServer, RefusesAFileThatIsNotAMissionHistoryNamingIt) {
  test::ScratchDir dir;
  HistoryServerOptions options;
  options.database = dir.file("missing.db");
  options.listen = std::make_pair(std::string("127.0.0.1"), static_cast<unsigned short>(0));
  try {
    HistoryServer server(options);
    FAIL() << "opened a file that is not there";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("missing.db"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace lf::server
