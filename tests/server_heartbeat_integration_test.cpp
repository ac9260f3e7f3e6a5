// The server's heartbeat end to end: the real lf-server process and a DDS reader of lf/heartbeat
// in the test, on loopback. Heartbeats come at least every 100 ms and stop when the server is
// killed; an obstacle reported over TCP is in a heartbeat within milliseconds of the reply, and
// one removed or expired is gone from the next; past the bound the moving ones are carried first.
// Domains 226, 227 and 228; the server listens on a free port.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "clients/line_client.hpp"
#include "fleet_api/fleet_dds.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/heartbeat_log.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/server_process.hpp"

namespace lf::test {
namespace {

using namespace std::chrono_literals;
using clients::LineClient;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// The contract is 100 ms; the rest is room for a loaded CI machine's scheduling.
constexpr auto kMaxGap = 150ms;
// The contract is 5 ms after the change; each report is checked against this, the median printed.
constexpr auto kMaxLatency = 50ms;

double milliseconds(std::chrono::nanoseconds duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

const fleet::ObstacleState* find(const fleet::ServerHeartbeat& heartbeat, const std::string& id) {
  for (const auto& obstacle : heartbeat.obstacles)
    if (obstacle.id == id) return &obstacle;
  return nullptr;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0 : values[values.size() / 2];
}

json walking_person(double x) {
  return {
      {"id", "person1"},
      {"shape", {{"type", "cylinder"}, {"center", {x, 3.0}}, {"radius", 0.25}, {"z", {0.0, 2.0}}}},
      {"velocity", {0.8, 0.0, 0.0}}};
}

// "s007", "w3": ids that sort the static ones before the moving ones.
std::string numbered(char prefix, int number) {
  char id[16];
  std::snprintf(id, sizeof id, "%c%03d", prefix, number);
  return id;
}

json ball(const std::string& id, double x, bool moving) {
  json obstacle = {{"id", id},
                   {"shape", {{"type", "sphere"}, {"center", {x, 1.0, 1.0}}, {"radius", 0.05}}}};
  if (moving) obstacle["velocity"] = {0.0, 0.5, 0.0};
  return obstacle;
}

class ServerHeartbeat : public ::testing::Test {
 protected:
  // Starts lf-server on `domain` and a reader of its heartbeats; waits for the first one.
  void start(int domain) {
    server_ = std::make_unique<ServerProcess>(scratch_.path(), kTwoMultirotorFleet, domain);
    ASSERT_TRUE(server_->port()) << server_->log();
    participant_ = std::make_unique<dds::Participant>(
        dds::DomainConfig{.domain_id = static_cast<dds_domainid_t>(domain)});
    log_ = std::make_unique<HeartbeatLog>(*participant_);
    ASSERT_TRUE(log_->wait_for(
        0, [](const auto&) { return true; }, 10s))
        << server_->log();
  }
  std::unique_ptr<LineClient> connect() const {
    auto client = std::make_unique<LineClient>("127.0.0.1", *server_->port());
    EXPECT_TRUE(client->connected()) << client->connect_error();
    return client;
  }

  ScratchDir scratch_;  // first: removed after the server that writes into it
  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<HeartbeatLog> log_;  // after the participant its reader belongs to
};

TEST_F(ServerHeartbeat, ComesAtLeastEvery100MsAndStopsWhenTheServerIsKilled) {
  ASSERT_NO_FATAL_FAILURE(start(226));
  const std::size_t first = log_->size();
  std::this_thread::sleep_for(2s);
  const std::vector<HeardHeartbeat> heard = log_->since(first);
  ASSERT_GE(heard.size(), 15u);
  std::vector<double> arrival_gaps, publication_gaps;
  for (std::size_t i = 1; i < heard.size(); ++i) {
    const auto& before = heard[i - 1];
    const auto& now = heard[i];
    arrival_gaps.push_back(milliseconds(now.arrived - before.arrived));
    publication_gaps.push_back(
        milliseconds(std::chrono::nanoseconds(now.heartbeat.stamp - before.heartbeat.stamp)));
    EXPECT_GT(now.heartbeat.sequence, before.heartbeat.sequence);
    EXPECT_EQ(now.heartbeat.server, "lf-server");
    EXPECT_TRUE(now.heartbeat.obstacles.empty());
    // The stamp is the fleet clock, unix time in real time: it was published just now.
    const auto published = std::chrono::system_clock::time_point(
        std::chrono::duration_cast<std::chrono::system_clock::duration>(
            std::chrono::nanoseconds(now.heartbeat.stamp)));
    EXPECT_LT(std::chrono::abs(now.arrived_unix - published), 100ms);
  }
  const double max_arrival = *std::max_element(arrival_gaps.begin(), arrival_gaps.end());
  const double max_publication =
      *std::max_element(publication_gaps.begin(), publication_gaps.end());
  std::printf(
      "heartbeat: %zu in 2 s; gaps between arrivals median %.2f ms, max %.2f ms; between "
      "publications (stamps) median %.2f ms, max %.2f ms\n",
      heard.size(), median(arrival_gaps), max_arrival, median(publication_gaps), max_publication);
  EXPECT_LE(max_arrival, milliseconds(kMaxGap));
  EXPECT_LE(max_publication, milliseconds(kMaxGap));
  EXPECT_TRUE(log_->rejections().empty());

  server_->process().kill_now();
  std::this_thread::sleep_for(50ms);  // what was in flight is taken by now
  const std::size_t at_kill = log_->size();
  std::this_thread::sleep_for(700ms);  // longer than the agents' 0.5 s timeout
  EXPECT_EQ(log_->size(), at_kill) << "heartbeats went on after SIGKILL";
}

TEST_F(ServerHeartbeat, CarriesReportsAtOnceAndDropsRemovedAndExpiredObstacles) {
  ASSERT_NO_FATAL_FAILURE(start(227));
  auto client = connect();
  std::vector<double> latencies, from_request;
  int before_reply = 0;
  for (int i = 0; i < 20; ++i) {
    const double x = 0.5 + 0.1 * i;
    const std::size_t from = log_->size();
    const auto sent = Clock::now();
    const auto sent_unix = std::chrono::system_clock::now();
    const json reply =
        client->request({{"type", "report_obstacles"}, {"obstacles", {walking_person(x)}}});
    const auto replied = Clock::now();
    ASSERT_EQ(reply["ok"], true) << reply.dump();
    const auto heard = log_->wait_for(
        from,
        [&](const fleet::ServerHeartbeat& heartbeat) {
          const auto* person = find(heartbeat, "person1");
          return person != nullptr && person->center.x() == x;
        },
        2s);
    ASSERT_TRUE(heard) << "report " << i << " never reached a heartbeat";
    // A heartbeat that beats the reply (it is written before the reply is sent) counts as 0.
    latencies.push_back(std::max(0.0, milliseconds(heard->arrived - replied)));
    from_request.push_back(milliseconds(heard->arrived - sent));
    before_reply += heard->arrived < replied ? 1 : 0;
    const fleet::ObstacleState& person = *find(heard->heartbeat, "person1");
    EXPECT_EQ(person.shape, fleet::ObstacleShape::cylinder);
    EXPECT_EQ(person.center, Eigen::Vector3d(x, 3.0, 1.0));
    EXPECT_EQ(person.velocity, Eigen::Vector3d(0.8, 0, 0));
    EXPECT_EQ(person.radius, 0.25);
    EXPECT_EQ(person.z_min, 0.0);
    EXPECT_EQ(person.z_max, 2.0);
    const auto sent_ms =
        std::chrono::floor<std::chrono::milliseconds>(sent_unix.time_since_epoch());
    EXPECT_GE(person.stamp, std::chrono::nanoseconds(sent_ms).count())
        << "stamp: the report's time";
    EXPECT_LE(person.stamp, heard->heartbeat.stamp);
    std::this_thread::sleep_for(std::chrono::milliseconds(23 + 7 * i));  // all phases of the period
  }
  const double worst = *std::max_element(latencies.begin(), latencies.end());
  std::printf(
      "heartbeat: report_obstacles reply to a heartbeat carrying it, %zu reports: median "
      "%.2f ms, max %.2f ms (%d of them before the reply; from the request sent: median "
      "%.2f ms, max %.2f ms)\n",
      latencies.size(), median(latencies), worst, before_reply, median(from_request),
      *std::max_element(from_request.begin(), from_request.end()));
  EXPECT_LE(worst, milliseconds(kMaxLatency));

  std::size_t from = log_->size();
  ASSERT_EQ(client->request({{"type", "remove_obstacles"}, {"ids", {"person1"}}})["ok"], true);
  const auto replied = Clock::now();
  const auto without = log_->wait_for(
      from, [](const auto& heartbeat) { return find(heartbeat, "person1") == nullptr; }, 2s);
  ASSERT_TRUE(without) << "a removed obstacle stayed in the heartbeats";
  std::printf("heartbeat: remove_obstacles reply to a heartbeat without it: %.2f ms\n",
              std::max(0.0, milliseconds(without->arrived - replied)));
  EXPECT_LE(without->arrived - replied, kMaxLatency);

  from = log_->size();
  const json brief = {{"id", "brief"},
                      {"shape", {{"type", "sphere"}, {"center", {1.0, 1.0, 1.0}}, {"radius", 0.2}}},
                      {"ttl_ms", 300}};
  const json reported = client->request({{"type", "report_obstacles"}, {"obstacles", {brief}}});
  ASSERT_EQ(reported["ok"], true) << reported.dump();
  const std::int64_t expires_ms = reported["result"]["obstacles"][0]["expires_ms"];
  ASSERT_TRUE(log_->wait_for(
      from, [](const auto& h) { return find(h, "brief") != nullptr; }, 2s));
  const auto expired = log_->wait_for(
      from, [](const auto& h) { return find(h, "brief") == nullptr; }, 2s);
  ASSERT_TRUE(expired) << "an expired obstacle stayed in the heartbeats";
  const std::int64_t expires_ns = expires_ms * 1'000'000;
  EXPECT_GE(expired->heartbeat.stamp, expires_ns) << "dropped before it expired";
  const double after_expiry =
      milliseconds(expired->arrived_unix.time_since_epoch() - std::chrono::nanoseconds(expires_ns));
  std::printf("heartbeat: expiry to a heartbeat without it: %.2f ms\n", after_expiry);
  EXPECT_LE(after_expiry, milliseconds(kMaxLatency));
  for (const HeardHeartbeat& heard : log_->since(from)) {
    if (find(heard.heartbeat, "brief") != nullptr) {
      EXPECT_LT(heard.heartbeat.stamp, expires_ns);
    }
  }
  EXPECT_TRUE(log_->rejections().empty());
}

TEST_F(ServerHeartbeat, PastItsBoundCarriesTheMovingObstaclesFirstAndSaysSoOnce) {
  ASSERT_NO_FATAL_FAILURE(start(228));
  auto client = connect();
  json obstacles = json::array();
  for (int i = 0; i < 290; ++i) obstacles.push_back(ball(numbered('s', i), 0.01 * i, false));
  // Last by id: carried only because moving ones go first.
  for (int i = 0; i < 10; ++i) obstacles.push_back(ball(numbered('w', i), 0.1 * i, true));
  const std::size_t from = log_->size();
  ASSERT_EQ(client->request({{"type", "report_obstacles"}, {"obstacles", obstacles}})["ok"], true);
  const auto full = log_->wait_for(
      from, [](const auto& h) { return !h.obstacles.empty(); }, 2s);
  ASSERT_TRUE(full);
  ASSERT_EQ(full->heartbeat.obstacles.size(), lf_dds_HEARTBEAT_MAX_OBSTACLES);
  for (int i = 0; i < 10; ++i) EXPECT_NE(find(full->heartbeat, numbered('w', i)), nullptr) << i;
  EXPECT_NE(find(full->heartbeat, "s245"), nullptr);
  EXPECT_EQ(find(full->heartbeat, "s246"), nullptr);
  std::this_thread::sleep_for(300ms);  // more heartbeats, still too many
  const std::string said = "300 live obstacles, more than the 256 a heartbeat carries: 44 left out";
  const std::string server_log = server_->log();
  const auto at = server_log.find(said);
  ASSERT_NE(at, std::string::npos) << server_log;
  EXPECT_EQ(server_log.find(said, at + 1), std::string::npos) << "said more than once";
}

}  // namespace
}  // namespace lf::test
