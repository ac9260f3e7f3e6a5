// Hostile samples at the server's DDS edge (issue 31, item 3): robot states from a writer of the
// raw IDL type, as another implementation or an attacker on the network would send them, with
// NaN, huge values, positions far outside the workspace, unknown robots, time stamps at the ends
// of time and enums out of range. The real FleetServer (TCP, SQLite, DDS on domain 173) must go
// on planning, keep each robot's last plausible state, and take good states again afterwards.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "clients/line_client.hpp"
#include "fleet_api/fleet_dds.hpp"
#include "server/fleet_server.hpp"
#include "tests/support/fork_pipe.hpp"
#include "tests/support/instances.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

constexpr dds_domainid_t kDomain = 173;

fleet::RobotState state_of(const std::string& robot, const Vec3& position) {
  fleet::RobotState state;
  state.robot = robot;
  state.stamp = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::system_clock::now().time_since_epoch())
                    .count();
  state.position = position;
  state.status = fleet::AgentStatus::holding;
  return state;
}

// The server's robots by id, over TCP.
std::map<std::string, json> robots_of(clients::LineClient& client) {
  std::map<std::string, json> robots;
  const json state = client.request(json{{"type", "get_state"}});
  for (const json& robot : state["result"]["robots"]) robots[robot["robot"]] = robot;
  return robots;
}

using Clock = std::chrono::steady_clock;
constexpr auto kHostileFrom = 6s, kHostileUntil = 8s;  // after the start

lf_dds_RobotState spoiled(const fleet::RobotState& good,
                          const std::function<void(lf_dds_RobotState&)>& spoil) {
  lf_dds_RobotState sample = dds::to_wire(good);
  spoil(sample);
  return sample;
}

// The hostile samples of one round, for robots a0..a3 (and one the fleet does not have).
std::vector<lf_dds_RobotState> hostile_round(const planner::Instance& fleet) {
  const auto& a = fleet.agents;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double huge = std::numeric_limits<double>::max();
  const auto at = [&](int i, const Vec3& shift = Vec3::Zero()) {
    return state_of(a[static_cast<std::size_t>(i)].id,
                    a[static_cast<std::size_t>(i)].start + shift);
  };
  return {spoiled(at(0), [&](auto& s) { s.position.x = nan; }),
          spoiled(at(1), [&](auto& s) { s.position.x = 1e300; }),
          spoiled(at(2), [&](auto& s) { s.velocity.y = huge; }),
          spoiled(at(3), [&](auto& s) { s.position.z = -1e6; }),
          spoiled(at(0), [&](auto& s) { s.status = static_cast<lf_dds_AgentStatus>(99); }),
          spoiled(at(1), [&](auto& s) { s.kind = static_cast<lf_dds_RobotKind>(7); }),
          spoiled(at(2), [&](auto& s) { s.tracking_error = -huge; }),
          spoiled(at(2), [&](auto& s) { s.acceleration.x = 1e200; }),
          spoiled(at(3), [&](auto& s) { s.position_uncertainty = 1e300; }),
          spoiled(at(3, Vec3(0.01, 0, 0)),
                  [&](auto& s) { s.stamp = std::numeric_limits<std::int64_t>::max(); }),
          spoiled(at(3, Vec3(0.02, 0, 0)),
                  [&](auto& s) { s.stamp = std::numeric_limits<std::int64_t>::min(); }),
          spoiled(state_of("zz99", Vec3(1, 1, 1)), [](auto&) {})};
}

// The robots' side, in a child forked before the parent has any DDS: every 100 ms each robot's
// state at its start, and from kHostileFrom to kHostileUntil each round also hostile samples
// through a writer of the raw IDL type; afterwards the states 10 cm along x, until the parent is
// done.
int robots_side(const planner::Instance& fleet, Clock::time_point start, int done) {
  dds::Participant participant(dds::DomainConfig{.domain_id = kDomain});
  dds::RobotStateWriter writer(participant);
  using Traits = dds::TopicTraits<fleet::RobotState>;
  const dds::Entity topic =
      dds::create_topic(participant, Traits::descriptor(), Traits::name, Traits::qos());
  const dds::Entity raw = dds::create_writer(participant, topic, Traits::qos());
  const std::vector<lf_dds_RobotState> hostile = hostile_round(fleet);
  for (pollfd watched{.fd = done, .events = POLLIN, .revents = 0}; poll(&watched, 1, 100) == 0;) {
    const auto t = Clock::now() - start;
    const Vec3 shift = t < kHostileUntil ? Vec3::Zero() : Vec3(0.1, 0, 0);
    for (const auto& agent : fleet.agents) writer.write(state_of(agent.id, agent.start + shift));
    writer.flush();
    if (t >= kHostileFrom && t < kHostileUntil)
      for (const lf_dds_RobotState& sample : hostile)
        static_cast<void>(dds_write(raw.get(), &sample));  // the serializer refuses some itself
  }
  return 0;
}

class HostileSamples : public ::testing::Test {
 protected:
  void SetUp() override {
    options_.fleet = random_arena(4, 5);
    start_ = Clock::now();
    child_ = fork_child([this](int done) { return robots_side(options_.fleet, start_, done); });
    ASSERT_GT(child_.pid, 0);
    options_.port = 0;
    options_.database = scratch_.file("missions.db");
    options_.dds.domain_id = kDomain;
    server_ = std::make_unique<server::FleetServer>(options_);
    thread_ = std::thread([this] { server_->run(); });
    client_ = std::make_unique<clients::LineClient>("127.0.0.1", server_->port());
  }
  void TearDown() override {
    close(child_.done_write_end);
    EXPECT_EQ(exit_status(child_.pid), 0) << "the robots' side failed";
    server_->stop();
    thread_.join();
  }

  // Until every robot is where the robots' side puts it (at its start, shifted), or the time is up.
  bool robots_at(const Vec3& shift, Clock::time_point until) {
    while (Clock::now() < until) {
      auto robots = robots_of(*client_);
      bool all = robots.size() == options_.fleet.agents.size();
      for (const auto& agent : options_.fleet.agents) {
        const json& position = robots[agent.id]["position"];
        all = all && position.is_array() &&
              std::abs(position[0].get<double>() - (agent.start + shift).x()) < 1e-9;
      }
      if (all) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }

  ScratchDir scratch_;
  server::ServerOptions options_;
  Clock::time_point start_;
  ForkedChild child_;
  std::unique_ptr<server::FleetServer> server_;
  std::thread thread_;
  std::unique_ptr<clients::LineClient> client_;
};

TEST_F(HostileSamples, TheServerKeepsEachRobotsLastPlausibleStateAndGoesOnPlanning) {
  ASSERT_TRUE(robots_at(Vec3::Zero(), start_ + kHostileFrom)) << "no good states before";
  const auto statistics = [&] {
    return client_->request(json{{"type", "get_state"}})["result"]["planner"]["statistics"];
  };
  const double replans_before = statistics()["replans"];
  // Checked all through the hostile rounds, not only after them.
  const auto& agents = options_.fleet.agents;
  std::this_thread::sleep_until(start_ + kHostileFrom);
  while (Clock::now() < start_ + kHostileUntil + 300ms) {
    const json state = client_->request(json{{"type", "get_state"}});
    ASSERT_TRUE(state["ok"]) << state;
    std::map<std::string, json> robots;
    for (const json& robot : state["result"]["robots"]) robots[robot["robot"]] = robot;
    ASSERT_EQ(robots.size(), agents.size());
    for (const auto& agent : agents) {
      const json& robot = robots.at(agent.id);
      ASSERT_TRUE(robot["position"].is_array()) << robot;
      for (int axis = 0; axis < 3; ++axis) {
        ASSERT_LT(std::abs(robot["position"][axis].get<double>() - agent.start[axis]), 0.15)
            << robot;
        ASSERT_LT(std::abs(robot["velocity"][axis].get<double>()), 100) << robot;
      }
      ASSERT_GE(robot["tracking_error"].get<double>(), 0) << robot;
      ASSERT_NE(robot["status"], "unseen") << robot;
    }
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_GT(statistics()["replans"].get<double>(), replans_before + 10) << "the planner stalled";
  // Not poisoned: the good states after the hostile ones are taken.
  EXPECT_TRUE(robots_at(Vec3(0.1, 0, 0), Clock::now() + 5s));
}

}  // namespace
}  // namespace lf::test
