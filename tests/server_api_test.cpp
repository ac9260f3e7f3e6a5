// The fleet server's TCP/JSON API end to end in one process: the real FleetServer (TCP on
// loopback, a real SQLite file, a DDS participant on its own domain) and raw TCP clients.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "clients/line_client.hpp"
#include "server/fleet_server.hpp"
#include "tests/support/instances.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

using nlohmann::json;

// Domains 200-209 belong to this file (each test its own: ctest runs them in parallel).
constexpr int kFirstDomain = 200;

server::ServerOptions options_for(const std::filesystem::path& database, int domain) {
  server::ServerOptions options;
  options.fleet = random_arena(4, 5);
  options.port = 0;
  options.database = database;
  options.dds.domain_id = static_cast<dds_domainid_t>(domain);
  return options;
}

// Runs a FleetServer on a thread for the test's lifetime.
class RunningServer {
 public:
  explicit RunningServer(server::ServerOptions options)
      : server_(std::make_unique<server::FleetServer>(std::move(options))),
        thread_([this] { server_->run(); }) {}
  ~RunningServer() {
    server_->stop();
    thread_.join();
  }
  unsigned short port() const { return server_->port(); }
  server::FleetServer& server() { return *server_; }

 private:
  std::unique_ptr<server::FleetServer> server_;
  std::thread thread_;
};

using clients::LineClient;

// A raw line (possibly malformed) and the reply line it gets.
json raw_request(LineClient& client, const std::string& line) {
  client.send_raw(line + "\n");
  const auto reply = client.read_line();
  return reply ? json::parse(*reply) : json();
}

std::string error_code(const json& reply) {
  return reply.is_object() && reply.contains("error") ? reply["error"]["code"].get<std::string>()
                                                      : "";
}

TEST(ServerApi, MalformedRequestsGetTheirErrorAndTheServerGoesOn) {
  const ScratchDir scratch;  // outlives the server, which writes its database there
  RunningServer running(options_for(scratch.file("missions.db"), kFirstDomain));
  LineClient bad("127.0.0.1", running.port()), good("127.0.0.1", running.port());
  ASSERT_TRUE(bad.connected() && good.connected());
  EXPECT_EQ(error_code(raw_request(bad, "{\"type\": \"hello\", \"id\": 1")), "invalid_argument");
  EXPECT_EQ(error_code(bad.request(json{{"type", "fly"}, {"id", 2}})), "invalid_argument");
  const json wrong_type = bad.request(
      json{{"type", "set_goals"}, {"id", 3}, {"goals", {{{"robot", "a00"}, {"position", "up"}}}}});
  EXPECT_EQ(error_code(wrong_type), "invalid_argument");
  EXPECT_EQ(wrong_type["id"], 3);
  EXPECT_NE(wrong_type["error"]["message"].get<std::string>().find("goals[0].position"),
            std::string::npos);
  const json unknown = bad.request(json{
      {"type", "set_goals"}, {"id", 4}, {"goals", {{{"robot", "zz9"}, {"position", {1, 1, 1}}}}}});
  EXPECT_EQ(error_code(unknown), "unknown_robot");
  // Outside the 6 x 6 x 2 m arena shrunk by the robot radius: refused, naming the axis.
  const json outside = bad.request(json{{"type", "set_goals"},
                                        {"id", 7},
                                        {"goals",
                                         {{{"robot", "a00"}, {"position", {1, 1, 1}}},
                                          {{"robot", "a01"}, {"position", {1, 5.9, 1}}}}}});
  EXPECT_EQ(error_code(outside), "invalid_argument");
  EXPECT_EQ(outside["error"]["field"], "goals[1].position");
  EXPECT_NE(outside["error"]["message"].get<std::string>().find("goals[1].position[1]: 5.9"),
            std::string::npos)
      << outside;
  // Nothing of a refused request takes effect: a00 has no goal.
  const json state = good.request(json{{"type", "get_state"}, {"id", 8}, {"robots", {"a00"}}});
  EXPECT_TRUE(state["result"]["robots"][0]["goal"].is_null()) << state;
  bad.send_raw(std::string(1024 * 1024 + 10, 'x') + "\n");
  EXPECT_EQ(error_code(json::parse(bad.read_line().value_or("null"))), "too_large");
  // The same connection and another one are still served.
  EXPECT_EQ(bad.request(json{{"type", "hello"}, {"id", 5}, {"protocol", 1}})["ok"], true);
  EXPECT_EQ(good.request(json{{"type", "get_state"}, {"id", 6}})["ok"], true);
}

TEST(ServerApi, TokensAndRolesAreCheckedOnEveryRequest) {
  const ScratchDir scratch;
  auto options = options_for(scratch.file("missions.db"), kFirstDomain + 1);
  options.access =
      api::AccessControl({{"viewer", "viewer-token-0123456789", api::Role::viewer},
                          {"allocator", "allocator-token-0123456789", api::Role::allocator}});
  RunningServer running(std::move(options));
  LineClient client("127.0.0.1", running.port());
  const json goal = {{"robot", "a00"}, {"position", {1, 1, 1}}};
  EXPECT_EQ(error_code(client.request(json{{"type", "get_state"}, {"id", 1}})), "unauthorized");
  EXPECT_EQ(client.request(json{{"type", "hello"},
                                {"id", 2},
                                {"protocol", 1},
                                {"token", "viewer-token-0123456789"}})["ok"],
            true);
  EXPECT_EQ(client.request(json{{"type", "get_state"}, {"id", 3}})["ok"], true);  // session token
  EXPECT_EQ(error_code(client.request(json{{"type", "set_goals"}, {"id", 4}, {"goals", {goal}}})),
            "forbidden");
  EXPECT_EQ(client.request(json{{"type", "set_goals"},
                                {"id", 5},
                                {"goals", {goal}},
                                {"token", "allocator-token-0123456789"}})["ok"],
            true);
  EXPECT_EQ(error_code(client.request(
                json{{"type", "pause"}, {"id", 6}, {"token", "allocator-token-0123456789"}})),
            "forbidden");
}

TEST(ServerApi, PauseResumeAndEmergencyStopFollowTheContract) {
  const ScratchDir scratch;
  RunningServer running(options_for(scratch.file("missions.db"), kFirstDomain + 4));
  LineClient client("127.0.0.1", running.port());
  EXPECT_EQ(error_code(client.request(json{{"type", "resume"}, {"id", 1}})), "conflict");
  EXPECT_EQ(client.request(json{{"type", "pause"}, {"id", 2}})["result"]["planner"], "paused");
  EXPECT_EQ(error_code(client.request(json{{"type", "pause"}, {"id", 3}})), "conflict");
  EXPECT_EQ(client.request(json{{"type", "resume"}, {"id", 4}})["result"]["planner"], "running");
  const json stop = client.request(json{{"type", "emergency_stop"}, {"id", 5}, {"mode", "land"}});
  EXPECT_EQ(stop["result"]["planner"], "emergency_stop");
  EXPECT_EQ(stop["result"]["robots"], 0);  // none has reported yet
  const json goal = {{"robot", "a00"}, {"position", {1, 1, 1}}};
  EXPECT_EQ(error_code(client.request(json{{"type", "set_goals"}, {"id", 6}, {"goals", {goal}}})),
            "conflict");
  EXPECT_EQ(client.request(json{{"type", "resume"}, {"id", 7}})["ok"], true);
  EXPECT_EQ(client.request(json{{"type", "set_goals"}, {"id", 8}, {"goals", {goal}}})["ok"], true);
}

TEST(ServerApi, GoalsAndObstaclesSurviveARestartFromTheDatabase) {
  const ScratchDir scratch;
  const auto database = scratch.file("missions.db");
  std::int64_t goal_id = 0;
  {
    RunningServer running(options_for(database, kFirstDomain + 2));
    LineClient client("127.0.0.1", running.port());
    const json reply =
        client.request(json{{"type", "set_goals"},
                            {"id", 1},
                            {"goals", {{{"robot", "a01"}, {"position", {2, 2, 1}}}}}});
    ASSERT_EQ(reply["ok"], true) << reply.dump();
    goal_id = reply["result"]["goals"][0]["goal_id"];
    const json obstacle = {
        {"id", "crate"}, {"shape", {{"type", "box"}, {"min", {3, 3, 0}}, {"max", {3.5, 3.5, 1}}}}};
    ASSERT_EQ(client.request(
                  json{{"type", "report_obstacles"}, {"id", 2}, {"obstacles", {obstacle}}})["ok"],
              true);
  }  // the server stops and its writer drains to disk
  RunningServer restarted(options_for(database, kFirstDomain + 3));
  LineClient client("127.0.0.1", restarted.port());
  const json state = client.request(json{{"type", "get_state"}, {"id", 3}, {"robots", {"a01"}}});
  ASSERT_EQ(state["ok"], true) << state.dump();
  EXPECT_EQ(state["result"]["robots"][0]["goal"]["goal_id"], goal_id);
  ASSERT_EQ(state["result"]["obstacles"].size(), 1u);
  EXPECT_EQ(state["result"]["obstacles"][0]["id"], "crate");
  // New goals continue the numbering.
  const json next = client.request(json{
      {"type", "set_goals"}, {"id", 4}, {"goals", {{{"robot", "a02"}, {"position", {4, 1, 1}}}}}});
  EXPECT_GT(next["result"]["goals"][0]["goal_id"].get<std::int64_t>(), goal_id);
  const json history = client.request(json{{"type", "get_history"}, {"id", 5}, {"kind", "goals"}});
  ASSERT_EQ(history["ok"], true) << history.dump();
  EXPECT_FALSE(history["result"]["items"].empty());
}

// A goal the planner could never take is refused when it is set, naming the field: within r of a
// static obstacle (the fleet file's or a reported one) or within 2r of another goal pursued
// alongside it; moving that other goal in the same request makes room.
TEST(ServerApi, TheMapIsSlicedAtTheAskedHeight) {
  const ScratchDir scratch;
  auto options = options_for(scratch.file("missions.db"), kFirstDomain + 6);
  options.fleet.octomap = wall_with_door_map(2.5, 3.5);
  RunningServer running(std::move(options));
  LineClient client("127.0.0.1", running.port());
  const json hello = client.request(json{{"type", "hello"}, {"protocol", 1}});
  ASSERT_TRUE(hello["ok"]) << hello;
  EXPECT_EQ(hello["result"]["world"]["map"]["resolution"], 0.1) << hello;
  // The wall at x = 3.0-3.1, y 0-6 but the door (2.5, 3.5): 60 cells less 10.
  const json slice = client.request(json{{"type", "get_map_slice"}, {"z", 1.03}});
  ASSERT_TRUE(slice["ok"]) << slice;
  EXPECT_EQ(slice["result"]["cells"].size(), 50u);
  EXPECT_EQ(slice["result"]["truncated"], false);
  for (const json& cell : slice["result"]["cells"]) {
    EXPECT_DOUBLE_EQ(cell[0].get<double>(), 3.05);
    EXPECT_DOUBLE_EQ(cell[2].get<double>(), 0.1);
    EXPECT_FALSE(cell[1].get<double>() > 2.5 && cell[1].get<double>() < 3.5) << cell;
  }
  EXPECT_TRUE(client.request(json{{"type", "get_map_slice"}, {"z", 7}})["result"]["cells"].empty());
  const json bad = client.request(json{{"type", "get_map_slice"}, {"z", "high"}});
  EXPECT_EQ(bad["error"]["field"], "z") << bad;
  EXPECT_EQ(error_code(client.request(json{{"type", "get_map_slice"}})), "invalid_argument");
}

TEST(ServerApi, TelemetryOlderThanTheRetentionIsDeletedOnSchedule) {
  const ScratchDir scratch;
  const auto now = storage::unix_ms_now();
  {
    storage::MissionStore store(
        {.path = scratch.file("missions.db"), .telemetry_period = std::chrono::milliseconds(0)});
    for (const storage::TimeMs age : {3'600'000, 120'000, 1'000})
      store.save_telemetry({.robot = "a00",
                            .time_ms = now - age,
                            .position = {1, 1, 1},
                            .velocity = {0, 0, 0},
                            .tracking_error = 0,
                            .status = fleet::AgentStatus::holding,
                            .plan_id = 0});
  }
  auto options = options_for(scratch.file("missions.db"), kFirstDomain + 7);
  options.telemetry_retention = std::chrono::minutes(1);
  options.retention_period = std::chrono::milliseconds(200);
  RunningServer running(std::move(options));
  LineClient client("127.0.0.1", running.port());
  const auto remaining = [&] {
    return client.request(json{{"type", "get_history"}, {"kind", "telemetry"}})["result"]["items"];
  };
  for (int i = 0; i < 50 && remaining().size() != 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const json items = remaining();
  ASSERT_EQ(items.size(), 1u) << items;
  EXPECT_EQ(items[0]["time_ms"], now - 1'000);
}

TEST(ServerApi, ClientsBeyondTheLimitAreToldSoAndClosed) {
  const ScratchDir scratch;
  auto options = options_for(scratch.file("missions.db"), kFirstDomain + 8);
  options.connection_limits.max_clients = 3;
  RunningServer running(std::move(options));
  std::vector<std::unique_ptr<LineClient>> clients;
  for (int i = 0; i < 3; ++i) {
    clients.push_back(std::make_unique<LineClient>("127.0.0.1", running.port()));
    ASSERT_TRUE(clients.back()->request(json{{"type", "hello"}, {"protocol", 1}})["ok"]);
  }
  LineClient extra("127.0.0.1", running.port());
  const auto refusal = extra.read_line();
  ASSERT_TRUE(refusal.has_value());
  const json refused = json::parse(*refusal);
  EXPECT_EQ(refused["error"]["code"], "rate_limited") << refused;
  EXPECT_EQ(refused["error"]["field"], "connection") << refused;
  EXPECT_FALSE(extra.read_line().has_value()) << "the refused connection stays open";
  // The clients it has go on; one gone, a new one is taken.
  EXPECT_TRUE(clients[0]->request(json{{"type", "get_state"}})["ok"]);
  clients.pop_back();
  bool taken = false;  // once the server has seen the close, which may take a moment under load
  for (int tries = 0; tries < 50 && !taken; ++tries) {
    LineClient next("127.0.0.1", running.port());
    const json reply = next.request(json{{"type", "hello"}, {"protocol", 1}});
    taken = reply.is_object() && reply.value("ok", false);
    if (!taken) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(taken);
}

TEST(ServerApi, AnObstacleReReportedIsRecordedOnceASecond) {
  const ScratchDir scratch;
  RunningServer running(options_for(scratch.file("missions.db"), kFirstDomain + 9));
  LineClient client("127.0.0.1", running.port());
  const auto report = [&](double x) {
    const json person = {{"id", "walker"},
                         {"shape", {{"type", "sphere"}, {"center", {x, 3, 1}}, {"radius", 0.3}}},
                         {"velocity", {0.5, 0, 0}}};
    return client.request(json{{"type", "report_obstacles"}, {"obstacles", {person}}});
  };
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(report(1 + 0.01 * i)["ok"]);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  ASSERT_TRUE(report(1.5)["ok"]);
  ASSERT_TRUE(client.request(json{{"type", "remove_obstacles"}, {"ids", {"walker"}}})["ok"]);
  running.server().store().flush();
  std::map<std::string, int> kinds;
  const json events = client.request(json{{"type", "get_history"}, {"kind", "events"}});
  for (const json& event : events["result"]["items"])
    if (event["subject"] == "walker") ++kinds[event["kind"].get<std::string>()];
  EXPECT_EQ(kinds["obstacle_changed"], 2);  // the first report, and the one a second later
  EXPECT_EQ(kinds["obstacle_removed"], 1);
}

TEST(ServerApi, GoalsThePlannerCouldNotTakeAreRefusedWhenSet) {
  const ScratchDir scratch;
  auto options = options_for(scratch.file("missions.db"), kFirstDomain + 5);
  options.fleet = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  options.fleet.obstacles.push_back(planner::CylinderObstacle{planner::Vec2(3, 3), 0.2, 0, 2});
  add_random_agents(options.fleet, 3, 1);
  RunningServer running(std::move(options));
  LineClient client("127.0.0.1", running.port());
  int id = 0;
  const auto set = [&](const json& goals) {
    return client.request(json{{"type", "set_goals"}, {"id", ++id}, {"goals", goals}});
  };
  const auto goal = [](const char* robot, double x, double y) {
    return json{{"robot", robot}, {"position", {x, y, 1.0}}};
  };
  const json pole = set(json::array({goal("a00", 3.1, 3.0)}));
  EXPECT_EQ(error_code(pole), "invalid_argument");
  EXPECT_EQ(pole["error"]["field"], "goals[0].position");
  EXPECT_NE(pole["error"]["message"].get<std::string>().find("static obstacle"), std::string::npos)
      << pole;
  const json pair = set(json::array({goal("a00", 1.0, 1.0), goal("a01", 1.3, 1.0)}));
  EXPECT_EQ(pair["error"]["field"], "goals[1].position") << pair;
  EXPECT_NE(pair["error"]["message"].get<std::string>().find("a00"), std::string::npos) << pair;
  const json first = set(json::array({goal("a00", 1.0, 1.0)}));
  ASSERT_EQ(first["ok"], true) << first;
  const json beside = set(json::array({goal("a01", 1.3, 1.0)}));
  EXPECT_EQ(beside["error"]["field"], "goals[0].position") << beside;
  EXPECT_NE(beside["error"]["message"].get<std::string>().find("a00's goal"), std::string::npos)
      << beside;
  EXPECT_EQ(set(json::array({goal("a00", 5.0, 5.0), goal("a01", 1.3, 1.0)}))["ok"],
            true);  // a00 makes room
  // 2r or more apart is fine, judged exactly as the planner judges it (no rounding up).
  EXPECT_EQ(set(json::array({goal("a02", 1.3, 1.4 + 1e-12)}))["ok"], true);
  const json crate = {{"id", "crate"},
                      {"shape", {{"type", "box"}, {"min", {4, 1, 0}}, {"max", {4.5, 1.5, 2}}}}};
  ASSERT_EQ(client.request(
                json{{"type", "report_obstacles"}, {"id", ++id}, {"obstacles", {crate}}})["ok"],
            true);
  const json boxed = set(json::array({goal("a02", 4.6, 1.2)}));
  EXPECT_EQ(boxed["error"]["field"], "goals[0].position") << boxed;
  EXPECT_NE(boxed["error"]["message"].get<std::string>().find("\"crate\""), std::string::npos)
      << boxed;
}

}  // namespace
}  // namespace lf::test
