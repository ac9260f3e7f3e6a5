// FleetClient against the real lf-server (a child process, real TCP, a SQLite file in a temp
// dir, two robots that never report: goals are still accepted): typed calls, errors, callbacks,
// a callback calling back into the client, reconnection, outages and prompt shutdown.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <regex>
#include <thread>

#include "clients/fleet_client.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using clients::ApiFailure;
using clients::ConnectionLost;
using clients::FleetClient;

// Domain 211 is this file's; the restart test needs a fixed port (17291), the others take any.
constexpr int kDomain = 211;
constexpr unsigned short kRestartPort = 17291;

const char* const kFleet = lf::test::kTwoMultirotorFleet;

const char* kTokens = R"({"tokens": [
  {"name": "dashboard", "token": "viewer-token-0123456789", "role": "viewer"},
  {"name": "allocator", "token": "allocator-token-0123456789", "role": "allocator"}
]})";

// Collects what callbacks deliver (on the client's reader thread) for the test thread to await.
template <class Item>
class Inbox {
 public:
  void push(Item item) {
    std::lock_guard lock(mutex_);
    items_.push_back(std::move(item));
    arrived_.notify_all();
  }
  // Waits up to `timeout` for an item satisfying `match`; returns it.
  template <class Match>
  std::optional<Item> wait_for(Match match, Clock::duration timeout = 5s) {
    std::unique_lock lock(mutex_);
    std::optional<Item> found;
    arrived_.wait_for(lock, timeout, [&] {
      for (const Item& item : items_) {
        if (match(item)) {
          found = item;
          return true;
        }
      }
      return false;
    });
    return found;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<Item> items_;
};

class FleetClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "fleet.json") << kFleet;
    std::ofstream(dir_ / "tokens.json") << kTokens;
  }
  void TearDown() override { server_.reset(); }

  // Starts lf-server on `port` (0: any free one) and returns the port once it listens.
  unsigned short start_server(unsigned short port = 0, bool tokens = false) {
    const std::string log = std::string("server-").append(std::to_string(++starts_)).append(".log");
    std::vector<std::string> args{LF_SERVER_BINARY,
                                  "--fleet",
                                  (dir_ / "fleet.json").string(),
                                  "--listen",
                                  std::string("127.0.0.1:").append(std::to_string(port)),
                                  "--db",
                                  (dir_ / "missions.db").string(),
                                  "--domain",
                                  std::to_string(kDomain)};
    if (tokens) {
      args.push_back("--tokens");
      args.push_back((dir_ / "tokens.json").string());
    }
    server_ = std::make_unique<ChildProcess>(args, dir_ / log);
    const std::regex listening("listening on [0-9.]+:([0-9]+),");
    const auto deadline = Clock::now() + 10s;
    while (Clock::now() < deadline) {
      std::smatch match;
      const std::string text = server_->log();
      if (std::regex_search(text, match, listening)) {
        return static_cast<unsigned short>(std::stoi(match[1].str()));
      }
      std::this_thread::sleep_for(20ms);
    }
    ADD_FAILURE() << "lf-server did not start: " << server_->log();
    return 0;
  }

  clients::ClientOptions options_for(unsigned short port) const {
    clients::ClientOptions options;
    options.port = port;
    options.client_name = "fleet-client-test";
    options.reply_timeout = 3s;
    options.backoff.initial = 50ms;
    options.backoff.max = 400ms;
    options.backoff.seed = 1;
    return options;
  }

  ScratchDir scratch_;  // first: removed after the processes that write into it
  const fs::path dir_ = scratch_.path();
  std::unique_ptr<ChildProcess> server_;
  int starts_ = 0;
};

clients::HistoryQuery goals_of(const std::string& robot) {
  clients::HistoryQuery query;
  query.kind = api::HistoryKind::goals;
  query.robots = {robot};
  query.limit = 10;
  return query;
}

// A loopback port nothing listens on (bound, then closed).
unsigned short free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t size = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  ::close(fd);
  return ntohs(address.sin_port);
}

template <class Call>
ApiFailure failure_of(Call call) {
  try {
    call();
  } catch (const ApiFailure& failure) {
    return failure;
  }
  ADD_FAILURE() << "expected an ApiFailure";
  return ApiFailure("", "", "");
}

TEST_F(FleetClientTest, TypedCallsAndTheServersErrors) {
  FleetClient client(options_for(start_server()));
  EXPECT_TRUE(client.connected());
  EXPECT_EQ(client.session().server, "lf-server");
  EXPECT_EQ(client.session().role, "operator");  // no token file: everyone is operator
  EXPECT_EQ(client.session().fleet.robots, 2);

  const auto acks = client.set_goals({{"cf01", {2.0, 2.0, 1.0}}, {"cf02", {3.0, 1.0, 1.0}}});
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].robot, "cf01");
  EXPECT_EQ(acks[0].state, "active");
  EXPECT_GT(acks[0].goal_id, 0);
  EXPECT_GT(acks[1].goal_id, acks[0].goal_id);

  const clients::FleetSnapshot state = client.get_state();
  ASSERT_EQ(state.robots.size(), 2u);
  const auto* cf01 = state.robot("cf01");
  ASSERT_NE(cf01, nullptr);
  EXPECT_FALSE(cf01->seen);  // no agent runs
  ASSERT_TRUE(cf01->goal.has_value());
  EXPECT_EQ(cf01->goal->goal_id, acks[0].goal_id);
  EXPECT_TRUE(cf01->goal->position.isApprox(Eigen::Vector3d(2.0, 2.0, 1.0)));
  EXPECT_EQ(state.planner.state, "running");
  EXPECT_TRUE(state.planner.statistics.contains("replans"));
  EXPECT_FALSE(state.planner.statistics.contains("evasions"));  // the reflex is gone (issue 26)
  // lf-server's defaults for multirotors (lf-server --help).
  EXPECT_DOUBLE_EQ(state.planner.commit_ahead_s, 0.2);
  EXPECT_DOUBLE_EQ(state.planner.robot_margin, 0.05);
  EXPECT_EQ(client.get_state({"cf02"}).robots.size(), 1u);

  const ApiFailure unknown = failure_of([&] { client.set_goals({{"cf09", {1, 1, 1}}}); });
  EXPECT_EQ(unknown.code(), "unknown_robot");
  EXPECT_EQ(unknown.field(), "goals[0].robot");
  EXPECT_EQ(unknown.error_code(), api::ErrorCode::unknown_robot);
  EXPECT_NE(std::string(unknown.what()).find("cf09"), std::string::npos);
  const ApiFailure twice = failure_of([&] {
    client.set_goals({{"cf01", {1, 1, 1}}, {"cf01", {2, 1, 1}}});
  });
  EXPECT_EQ(twice.code(), "invalid_argument");
  EXPECT_EQ(twice.field(), "goals[1].robot");
  EXPECT_EQ(failure_of([&] { client.get_state({"cf09"}); }).field(), "robots[0]");

  const auto reported = client.report_obstacles(
      {{"ball", api::SphereShape{{2, 2, 1.5}, 0.3}, Eigen::Vector3d(0.1, 0, 0), 60000},
       {"crate", api::BoxShape{{3, 3, 0}, {3.2, 3.2, 1}}, std::nullopt, std::nullopt},
       {"pole", api::CylinderShape{{1, 3}, 0.1, 0, 2}, std::nullopt, std::nullopt}});
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_TRUE(reported[0].created);
  EXPECT_TRUE(reported[0].expires_ms.has_value());
  EXPECT_FALSE(reported[1].expires_ms.has_value());
  EXPECT_EQ(client.get_state().obstacles.size(), 3u);
  const ApiFailure moving_box = failure_of([&] {
    client.report_obstacles({{"crate", api::BoxShape{{3, 3, 0}, {3.2, 3.2, 1}},
                              Eigen::Vector3d(0.1, 0, 0), std::nullopt}});
  });
  EXPECT_EQ(moving_box.field(), "obstacles[0].velocity");
  const auto removed = client.remove_obstacles({"ball", "ghost"});
  EXPECT_EQ(removed.removed, std::vector<std::string>{"ball"});
  EXPECT_EQ(removed.unknown, std::vector<std::string>{"ghost"});

  const auto cancelled = client.cancel_goal_ids({acks[0].goal_id});
  ASSERT_EQ(cancelled.size(), 1u);
  EXPECT_EQ(cancelled[0].robot, "cf01");
  EXPECT_EQ(failure_of([&] { client.cancel_goal_ids({acks[1].goal_id + 1000}); }).code(),
            "not_found");
  const auto by_robot = client.cancel_goals_for({"cf02", "cf01"});
  ASSERT_EQ(by_robot.size(), 1u);
  EXPECT_EQ(by_robot[0].goal_id, acks[1].goal_id);

  EXPECT_TRUE(client.get_plan().contains("plan_id"));
  // The server records history in batches: the goals appear within its flush interval.
  nlohmann::json page;
  const auto deadline = Clock::now() + 5s;
  do {
    page = client.get_history(goals_of("cf01"));
    if (!page["items"].empty()) break;
    std::this_thread::sleep_for(100ms);
  } while (Clock::now() < deadline);
  ASSERT_EQ(page["items"].size(), 1u) << page.dump();
  EXPECT_EQ(page["items"][0]["goal_id"], acks[0].goal_id);

  // The escape hatch: any request as JSON; its id is the client's.
  const nlohmann::json settings =
      client.request({{"type", "set_planner"}, {"id", "mine"}, {"rate_hz", 4.0}});
  EXPECT_EQ(settings["rate_hz"], 4.0);
  const ApiFailure bad_type = failure_of([&] { client.request({{"type", "fly"}}); });
  EXPECT_EQ(bad_type.code(), "invalid_argument");
  EXPECT_EQ(bad_type.field(), "type");
}

TEST_F(FleetClientTest, RolesComeFromTheTokenFile) {
  const unsigned short port = start_server(0, true);
  clients::ClientOptions viewer_options = options_for(port);
  viewer_options.token = "viewer-token-0123456789";
  FleetClient viewer(viewer_options);
  EXPECT_EQ(viewer.session().role, "viewer");
  EXPECT_EQ(viewer.get_state().robots.size(), 2u);
  const ApiFailure forbidden = failure_of([&] { viewer.set_goals({{"cf01", {2, 2, 1}}}); });
  EXPECT_EQ(forbidden.code(), "forbidden");
  EXPECT_EQ(forbidden.field(), "token");
  EXPECT_EQ(forbidden.error_code(), api::ErrorCode::forbidden);

  clients::ClientOptions allocator_options = options_for(port);
  allocator_options.token = "allocator-token-0123456789";
  FleetClient allocator(allocator_options);
  EXPECT_EQ(allocator.session().role, "allocator");
  EXPECT_EQ(allocator.set_goals({{"cf01", {2, 2, 1}}}).size(), 1u);
  EXPECT_EQ(failure_of([&] { allocator.request({{"type", "pause"}}); }).code(), "forbidden");

  clients::ClientOptions stranger = options_for(port);
  stranger.token = "not-a-known-token-000";
  const ApiFailure refused = failure_of([&] { FleetClient client(stranger); });
  EXPECT_EQ(refused.code(), "unauthorized");
}

TEST_F(FleetClientTest, CallbacksReceiveGoalEventsObstacleChangesAndServerEvents) {
  FleetClient client(options_for(start_server()));
  Inbox<clients::GoalEvent> goals;
  Inbox<clients::ObstacleChange> obstacles;
  Inbox<clients::ServerEvent> events;
  client.on_goal_event([&](const clients::GoalEvent& event) { goals.push(event); });
  client.on_obstacle_change([&](const clients::ObstacleChange& change) { obstacles.push(change); });
  client.on_server_event([&](const clients::ServerEvent& event) { events.push(event); });

  const auto first = client.set_goals({{"cf01", {2, 2, 1}}}).at(0);
  const auto second = client.set_goals({{"cf01", {3, 3, 1}}}).at(0);
  const auto created = goals.wait_for(
      [&](const auto& e) { return e.goal_id == first.goal_id && !e.from.has_value(); });
  ASSERT_TRUE(created.has_value());
  EXPECT_EQ(created->robot, "cf01");
  EXPECT_TRUE(created->position.isApprox(Eigen::Vector3d(2, 2, 1)));
  EXPECT_GT(created->time_ms, 0);
  EXPECT_TRUE(goals.wait_for(
      [&](const auto& e) { return e.goal_id == first.goal_id && e.to == "active"; }));
  const auto superseded = goals.wait_for(
      [&](const auto& e) { return e.goal_id == first.goal_id && e.to == "cancelled"; });
  ASSERT_TRUE(superseded.has_value());
  EXPECT_EQ(superseded->reason.rfind("superseded", 0), 0u) << superseded->reason;
  EXPECT_TRUE(goals.wait_for([&](const auto& e) { return e.goal_id == second.goal_id; }));

  client.report_obstacles({{"ball", api::SphereShape{{2, 2, 1.5}, 0.3}, {}, {}}});
  client.remove_obstacles({"ball"});
  const auto upserted = obstacles.wait_for([](const auto& c) { return c.change == "upserted"; });
  ASSERT_TRUE(upserted.has_value());
  EXPECT_EQ(upserted->id, "ball");
  EXPECT_EQ(upserted->obstacle["shape"]["type"], "sphere");
  const auto gone = obstacles.wait_for([](const auto& c) { return c.change == "removed"; });
  ASSERT_TRUE(gone.has_value());
  EXPECT_TRUE(gone->obstacle.is_null());

  client.request({{"type", "pause"}});
  EXPECT_TRUE(events.wait_for([](const auto& e) { return e.kind == "planner_paused"; }));

  // Unsubscribed: no more obstacle changes.
  client.unsubscribe(api::Stream::obstacle_changes);
  const std::size_t seen = obstacles.size();
  client.report_obstacles({{"ball2", api::SphereShape{{2, 2, 1.5}, 0.3}, {}, {}}});
  client.set_goals({{"cf02", {1, 2, 1}}});  // a later event on another stream as a fence
  EXPECT_TRUE(goals.wait_for([](const auto& e) { return e.robot == "cf02"; }));
  EXPECT_EQ(obstacles.size(), seen);
  EXPECT_EQ(client.callback_errors(), 0) << client.last_callback_error();
}

TEST_F(FleetClientTest, ACallbackMayCallTheClient) {
  FleetClient client(options_for(start_server()));
  Inbox<clients::GoalEvent> goals;
  Inbox<std::string> nested;
  client.on_goal_event([&](const clients::GoalEvent& event) {
    goals.push(event);
    if (event.from || event.robot != "cf01") return;
    // On the reader thread: a query, a cancel and a new subscription, each waiting for its reply.
    const auto state = client.get_state({"cf01"});
    nested.push(std::string("state:").append(std::to_string(state.robots.at(0).goal->goal_id)));
    const auto cancelled = client.cancel_goal_ids({event.goal_id});
    nested.push(std::string("cancelled:").append(std::to_string(cancelled.at(0).goal_id)));
    client.on_obstacle_change([&](const clients::ObstacleChange& change) {
      nested.push(std::string("obstacle:").append(change.id));
    });
    nested.push("subscribed");
  });
  // Meanwhile another thread keeps making requests.
  std::atomic<bool> done{false};
  std::atomic<int> answered{0};
  std::atomic<int> failed{0};
  std::thread other([&] {
    while (!done) {
      try {
        client.get_plan();
        ++answered;
      } catch (const std::exception&) {
        ++failed;
      }
      std::this_thread::sleep_for(10ms);  // the server allows 200 requests/s per connection
    }
  });
  const auto ack = client.set_goals({{"cf01", {2, 2, 1}}}).at(0);
  const std::string id = std::to_string(ack.goal_id);
  EXPECT_TRUE(nested.wait_for([&](const auto& s) { return s == "state:" + id; }));
  EXPECT_TRUE(nested.wait_for([&](const auto& s) { return s == "cancelled:" + id; }));
  ASSERT_TRUE(nested.wait_for([](const auto& s) { return s == "subscribed"; }));
  EXPECT_TRUE(goals.wait_for(
      [&](const auto& e) { return e.goal_id == ack.goal_id && e.to == "cancelled"; }));
  client.report_obstacles({{"crate", api::BoxShape{{3, 3, 0}, {3.2, 3.2, 1}}, {}, {}}});
  EXPECT_TRUE(nested.wait_for([](const auto& s) { return s == "obstacle:crate"; }));
  const auto deadline = Clock::now() + 5s;
  while (answered < 5 && Clock::now() < deadline) std::this_thread::sleep_for(10ms);
  done = true;
  other.join();
  EXPECT_GT(answered.load(), 0);
  EXPECT_EQ(failed.load(), 0);
  EXPECT_EQ(client.callback_errors(), 0) << client.last_callback_error();
}

TEST_F(FleetClientTest, ReconnectsAfterARestartAndRenewsItsStreams) {
  start_server(kRestartPort);
  FleetClient client(options_for(kRestartPort));
  Inbox<bool> connection;
  Inbox<clients::GoalEvent> goals;
  Inbox<clients::ObstacleChange> obstacles;
  client.on_connection([&](bool up) { connection.push(up); });
  client.on_goal_event([&](const clients::GoalEvent& event) { goals.push(event); });
  client.on_obstacle_change([&](const clients::ObstacleChange& change) { obstacles.push(change); });
  const auto before = client.set_goals({{"cf01", {2, 2, 1}}}).at(0);
  ASSERT_TRUE(goals.wait_for([&](const auto& e) { return e.goal_id == before.goal_id; }));
  // The server records in batches: wait until the goal is in the file before killing it.
  const auto recorded_by = Clock::now() + 5s;
  while (client.get_history(goals_of("cf01"))["items"].empty() && Clock::now() < recorded_by) {
    std::this_thread::sleep_for(50ms);
  }

  server_->kill_now();
  ASSERT_TRUE(connection.wait_for([](bool up) { return !up; }));
  EXPECT_FALSE(client.connected());
  // During the outage requests fail at once, with what to check.
  const auto asked = Clock::now();
  try {
    client.get_state();
    ADD_FAILURE() << "get_state succeeded without a server";
  } catch (const ConnectionLost& lost) {
    EXPECT_NE(std::string(lost.what()).find("127.0.0.1:17291"), std::string::npos) << lost.what();
  }
  EXPECT_LT(Clock::now() - asked, 200ms);
  EXPECT_THROW(client.set_goals({{"cf01", {3, 3, 1}}}), ConnectionLost);

  std::this_thread::sleep_for(500ms);  // a few failed attempts
  start_server(kRestartPort);
  ASSERT_TRUE(connection.wait_for([](bool up) { return up; }, 10s)) << server_->log();
  EXPECT_TRUE(client.connected());
  EXPECT_EQ(client.reconnections(), 1);
  EXPECT_EQ(client.session().fleet.active_goals, 1);  // restored from the database

  // Both streams were renewed on the new connection.
  const auto after = client.set_goals({{"cf02", {1, 2, 1}}}).at(0);
  EXPECT_GT(after.goal_id, before.goal_id);
  EXPECT_TRUE(goals.wait_for([&](const auto& e) { return e.goal_id == after.goal_id; }));
  client.report_obstacles({{"ball", api::SphereShape{{2, 2, 1.5}, 0.3}, {}, {}}});
  EXPECT_TRUE(obstacles.wait_for([](const auto& c) { return c.id == "ball"; }));
}

TEST_F(FleetClientTest, DestructionMidBackoffIsPrompt) {
  clients::ClientOptions options = options_for(start_server());
  options.backoff.initial = 30s;  // the reader thread sleeps long after the drop
  options.backoff.max = 30s;
  auto client = std::make_unique<FleetClient>(options);
  server_->kill_now();
  const auto deadline = Clock::now() + 5s;
  while (client->connected() && Clock::now() < deadline) std::this_thread::sleep_for(10ms);
  ASSERT_FALSE(client->connected());
  const auto start = Clock::now();
  client.reset();
  EXPECT_LT(Clock::now() - start, 500ms);
}

TEST_F(FleetClientTest, AnUnreachableOrSilentServerFailsWithConnectionLost) {
  // Nothing listens (a port just freed): the constructor says what to check.
  const unsigned short closed_port = free_port();
  const std::string where = std::string("127.0.0.1:").append(std::to_string(closed_port));
  try {
    FleetClient client(options_for(closed_port));
    ADD_FAILURE() << "connected to nothing";
  } catch (const ConnectionLost& lost) {
    EXPECT_NE(std::string(lost.what()).find(std::string("is lf-server running at ").append(where)),
              std::string::npos)
        << lost.what();
  }
  // A peer that accepts but never answers: the hello times out.
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(listener, 4), 0);
  socklen_t size = sizeof address;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &size);
  clients::ClientOptions options = options_for(ntohs(address.sin_port));
  options.reply_timeout = 300ms;
  const auto start = Clock::now();
  try {
    FleetClient client(options);
    ADD_FAILURE() << "a silent peer answered";
  } catch (const ConnectionLost& lost) {
    EXPECT_NE(std::string(lost.what()).find("no reply to hello"), std::string::npos) << lost.what();
  }
  EXPECT_LT(Clock::now() - start, 2s);
  ::close(listener);
}

}  // namespace
}  // namespace lf::test
