// The fleet server's TCP/JSON API end to end in one process: the real FleetServer (TCP on
// loopback, a real SQLite file, a DDS participant on its own domain) and raw TCP clients.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "server/fleet_server.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using nlohmann::json;

// Domains 200-209 belong to this file (each test its own: ctest runs them in parallel).
constexpr int kFirstDomain = 200;

std::filesystem::path fresh_database(const std::string& name) {
  const auto directory = std::filesystem::temp_directory_path() /
                         ("lf_server_api_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory / "missions.db";
}

server::ServerOptions options_for(const std::filesystem::path& database, int domain) {
  server::ServerOptions options;
  options.fleet = random_arena(4, 5);
  options.port = 0;
  options.database = database;
  options.dds_domain = domain;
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

// A blocking line client over a raw socket, with a receive timeout so that a test never hangs.
class Client {
 public:
  explicit Client(unsigned short port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval timeout{5, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  }
  ~Client() { ::close(fd_); }
  bool connected() const { return connected_; }
  void send_raw(const std::string& bytes) {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
      const auto n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return;
      sent += static_cast<std::size_t>(n);
    }
  }
  std::string line() {
    for (;;) {
      if (const auto end = buffer_.find('\n'); end != std::string::npos) {
        std::string line = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        return line;
      }
      char chunk[4096];
      const auto n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n <= 0) return {};
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }
  json request(const std::string& raw) {
    send_raw(raw + "\n");
    const std::string reply = line();
    return reply.empty() ? json() : json::parse(reply);
  }
  json request(const json& message) { return request(message.dump()); }

 private:
  int fd_;
  bool connected_ = false;
  std::string buffer_;
};

std::string error_code(const json& reply) {
  return reply.is_object() && reply.contains("error") ? reply["error"]["code"].get<std::string>()
                                                      : "";
}

TEST(ServerApi, MalformedRequestsGetTheirErrorAndTheServerGoesOn) {
  RunningServer running(options_for(fresh_database("malformed"), kFirstDomain));
  Client bad(running.port()), good(running.port());
  ASSERT_TRUE(bad.connected() && good.connected());
  EXPECT_EQ(error_code(bad.request(std::string("{\"type\": \"hello\", \"id\": 1"))), "invalid_argument");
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
  bad.send_raw(std::string(1024 * 1024 + 10, 'x') + "\n");
  EXPECT_EQ(error_code(json::parse(bad.line())), "too_large");
  // The same connection and another one are still served.
  EXPECT_EQ(bad.request(json{{"type", "hello"}, {"id", 5}, {"protocol", 1}})["ok"], true);
  EXPECT_EQ(good.request(json{{"type", "get_state"}, {"id", 6}})["ok"], true);
}

TEST(ServerApi, TokensAndRolesAreCheckedOnEveryRequest) {
  auto options = options_for(fresh_database("tokens"), kFirstDomain + 1);
  options.access =
      api::AccessControl({{"viewer", "viewer-token-0123456789", api::Role::viewer},
                          {"allocator", "allocator-token-0123456789", api::Role::allocator}});
  RunningServer running(std::move(options));
  Client client(running.port());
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

TEST(ServerApi, GoalsAndObstaclesSurviveARestartFromTheDatabase) {
  const auto database = fresh_database("restart");
  std::int64_t goal_id = 0;
  {
    RunningServer running(options_for(database, kFirstDomain + 2));
    Client client(running.port());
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
  Client client(restarted.port());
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

}  // namespace
}  // namespace lf::test
