// The heartbeat's obstacles without the network: the fleet model wakes a waiter on every change
// to its reported obstacles (and only then), and the live ones are converted and chosen as the
// server's heartbeat carries them (expired ones out, moving ones first past the bound).
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "fleet_api/lf_fleet.h"
#include "server/fleet_model.hpp"
#include "server/heartbeat_obstacles.hpp"

namespace lf::test {
namespace {

using namespace std::chrono_literals;
using server::FleetModel;
using server::ReportedObstacle;
using Clock = std::chrono::steady_clock;
using Vec3 = planner::Vec3;

ReportedObstacle sphere(const std::string& id, Vec3 center, double radius) {
  ReportedObstacle obstacle;
  obstacle.id = id;
  obstacle.shape = planner::SphereObstacle{center, radius};
  return obstacle;
}

ReportedObstacle person(const std::string& id, Vec3 velocity) {
  ReportedObstacle obstacle;
  obstacle.id = id;
  obstacle.shape = planner::CylinderObstacle{planner::Vec2(0.5, 3), 0.25, 0, 1.8};
  obstacle.velocity = velocity;
  return obstacle;
}

std::vector<std::string> ids_of(const std::vector<fleet::ObstacleState>& obstacles) {
  std::vector<std::string> ids;
  for (const auto& obstacle : obstacles) ids.push_back(obstacle.id);
  return ids;
}

TEST(HeartbeatObstacles, EachShapeIsSentAsReported) {
  ReportedObstacle walking = person("person1", Vec3(0.8, 0, 0.3));
  walking.updated_ms = 1'767'225'600'123;
  const fleet::ObstacleState cylinder = server::obstacle_state(walking);
  EXPECT_EQ(cylinder.shape, fleet::ObstacleShape::cylinder);
  EXPECT_EQ(cylinder.stamp, 1'767'225'600'123'000'000);
  EXPECT_EQ(cylinder.center, Vec3(0.5, 3, 0.9));  // z midway up
  EXPECT_EQ(cylinder.velocity, Vec3(0.8, 0, 0));  // vz is ignored for cylinders
  EXPECT_EQ(cylinder.radius, 0.25);
  EXPECT_EQ(cylinder.z_min, 0);
  EXPECT_EQ(cylinder.z_max, 1.8);

  ReportedObstacle crate;
  crate.id = "crate";
  crate.shape = planner::BoxObstacle{Vec3(4, 0, 0), Vec3(4.2, 2, 2)};
  const fleet::ObstacleState box = server::obstacle_state(crate);
  EXPECT_EQ(box.shape, fleet::ObstacleShape::box);
  EXPECT_TRUE(box.center.isApprox(Vec3(4.1, 1, 1)));
  EXPECT_TRUE(box.half_extents.isApprox(Vec3(0.1, 1, 1)));
  EXPECT_EQ(box.radius, 0);

  const fleet::ObstacleState ball = server::obstacle_state(sphere("ball", Vec3(3, 3, 1.5), 0.3));
  EXPECT_EQ(ball.shape, fleet::ObstacleShape::sphere);
  EXPECT_EQ(ball.center, Vec3(3, 3, 1.5));
  EXPECT_EQ(ball.radius, 0.3);
}

TEST(HeartbeatObstacles, SizesPastTheWireBoundAreSentAtTheBound) {
  const auto huge = server::obstacle_state(sphere("huge", Vec3::Zero(), 1e300));
  EXPECT_EQ(huge.radius, lf_dds_OBSTACLE_MAX_EXTENT);
  ReportedObstacle everywhere;
  everywhere.id = "everywhere";
  everywhere.shape = planner::BoxObstacle{Vec3::Constant(-1.7e308), Vec3::Constant(1.7e308)};
  const auto box = server::obstacle_state(everywhere);
  EXPECT_EQ(box.center, Vec3::Zero());  // no overflow on the way
  EXPECT_EQ(box.half_extents, Vec3::Constant(lf_dds_OBSTACLE_MAX_EXTENT));
}

TEST(HeartbeatObstacles, ExpiredOnesAreLeftOutAndTheNextExpiryIsKnown) {
  ReportedObstacle gone = sphere("gone", Vec3::Zero(), 0.1);
  gone.expires_ms = 1000;  // expired at 1000 exactly
  ReportedObstacle soon = sphere("soon", Vec3::Zero(), 0.1);
  soon.expires_ms = 1001;
  ReportedObstacle later = sphere("later", Vec3::Zero(), 0.1);
  later.expires_ms = 5000;
  const auto obstacles = server::heartbeat_obstacles(
      {later, gone, sphere("stays", Vec3::Zero(), 0.1), soon}, 1000, 256);
  EXPECT_EQ(ids_of(obstacles.carried), (std::vector<std::string>{"later", "soon", "stays"}));
  EXPECT_EQ(obstacles.live, 3u);
  EXPECT_EQ(obstacles.next_expiry, 1001);
  EXPECT_FALSE(server::heartbeat_obstacles({sphere("stays", Vec3::Zero(), 0.1)}, 1000, 256)
                   .next_expiry.has_value());
}

TEST(HeartbeatObstacles, PastTheBoundMovingOnesGoFirstThenById) {
  const std::vector<ReportedObstacle> reported = {
      sphere("a", Vec3::Zero(), 0.1), person("z-walker", Vec3(1, 0, 0)),
      sphere("b", Vec3::Zero(), 0.1), person("m-walker", Vec3(0, 1, 0)),
      sphere("c", Vec3::Zero(), 0.1)};
  const auto obstacles = server::heartbeat_obstacles(reported, 0, 3);
  EXPECT_EQ(ids_of(obstacles.carried), (std::vector<std::string>{"m-walker", "z-walker", "a"}));
  EXPECT_EQ(obstacles.live, 5u);
}

TEST(FleetModelObstacleChanges, EveryChangeWakesAWaiterAndNothingElseDoes) {
  FleetModel fleet({}, {});
  const auto far = Clock::now() + 10s;
  std::uint64_t seen = fleet.obstacles_version();

  // A waiter that is already asleep is woken by a report from another thread.
  auto waiter = std::async(std::launch::async, [&] {
    return fleet.wait_for_obstacle_change(seen, far, std::stop_token{});
  });
  std::this_thread::sleep_for(50ms);
  ReportedObstacle brief = sphere("brief", Vec3::Zero(), 0.1);
  brief.expires_ms = 2000;
  const auto reported_at = Clock::now();
  fleet.upsert_obstacles({brief}, 1000);
  ASSERT_EQ(waiter.wait_for(5s), std::future_status::ready);
  EXPECT_LT(Clock::now() - reported_at, 1s);
  EXPECT_NE(waiter.get(), seen);
  seen = fleet.obstacles_version();

  fleet.remove_obstacles({"ghost"});  // unknown: nothing changed
  fleet.expire_obstacles(1999);       // not yet
  fleet.on_robot_state({}, 0);        // not an obstacle change
  EXPECT_EQ(fleet.wait_for_obstacle_change(seen, Clock::now() + 20ms, {}), seen);

  fleet.expire_obstacles(2000);
  EXPECT_NE(fleet.wait_for_obstacle_change(seen, far, {}), seen);
  seen = fleet.obstacles_version();
  fleet.upsert_obstacles({brief}, 3000);
  seen = fleet.obstacles_version();
  fleet.remove_obstacles({"brief"});
  EXPECT_NE(fleet.wait_for_obstacle_change(seen, far, {}), seen);
}

TEST(FleetModelObstacleChanges, AStopRequestEndsTheWait) {
  const FleetModel fleet({}, {});
  std::stop_source stop;
  auto waiter = std::async(std::launch::async, [&] {
    return fleet.wait_for_obstacle_change(fleet.obstacles_version(), Clock::now() + 10s,
                                          stop.get_token());
  });
  std::this_thread::sleep_for(20ms);
  stop.request_stop();
  EXPECT_EQ(waiter.wait_for(5s), std::future_status::ready);
}

}  // namespace
}  // namespace lf::test
