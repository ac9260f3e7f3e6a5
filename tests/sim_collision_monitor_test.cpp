// The ground-truth monitor: point-to-primitive distances, one event per collision onset with the
// right distances, closest approaches, envelope breaches, robot-person contacts and who is at
// fault for them; and the scripted moving obstacles it watches.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_fleet/collision_monitor.hpp"
#include "sim_fleet/primitive_distance.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

namespace lf::sim {
namespace {

using world::BoxObstacle;
using world::CylinderObstacle;
using world::SphereObstacle;
using V3 = Eigen::Vector3d;

constexpr fleet::TimeNs kTick = 1'000'000;

TEST(PrimitiveDistance, Sphere) {
  const SphereObstacle sphere{{1, 2, 3}, 0.5};
  EXPECT_DOUBLE_EQ(signed_distance(V3(1, 2, 5), sphere), 1.5);
  EXPECT_NEAR(signed_distance(V3(2, 3, 4), sphere), std::sqrt(3.0) - 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(signed_distance(V3(1, 2.2, 3), sphere), -0.3);
}

TEST(PrimitiveDistance, VerticalCylinder) {
  const CylinderObstacle cylinder{{1, 1}, 0.5, 0.0, 2.0};
  EXPECT_DOUBLE_EQ(signed_distance(V3(3, 1, 1), cylinder), 1.5);       // beside
  EXPECT_DOUBLE_EQ(signed_distance(V3(1.2, 1, 2.7), cylinder), 0.7);   // above the cap
  EXPECT_DOUBLE_EQ(signed_distance(V3(1, 1, -0.25), cylinder), 0.25);  // below
  EXPECT_NEAR(signed_distance(V3(1, 4.5, 6), cylinder), 5.0, 1e-12);   // past the rim: 3-4-5
  EXPECT_DOUBLE_EQ(signed_distance(V3(1.1, 1, 1), cylinder), -0.4);    // inside, nearest side
  EXPECT_NEAR(signed_distance(V3(1, 1, 1.9), cylinder), -0.1, 1e-12);  // inside, nearest cap
}

TEST(PrimitiveDistance, AxisAlignedBox) {
  const BoxObstacle box{{0, 0, 0}, {2, 1, 1}};
  EXPECT_DOUBLE_EQ(signed_distance(V3(3, 0.5, 0.5), box), 1.0);             // a face
  EXPECT_NEAR(signed_distance(V3(3, 2, 0.5), box), std::sqrt(2.0), 1e-15);  // an edge
  EXPECT_NEAR(signed_distance(V3(-1, -2, 3), box), std::sqrt(9.0), 1e-15);  // a corner (1,2,2)
  EXPECT_DOUBLE_EQ(signed_distance(V3(1.5, 0.5, 0.5), box), -0.5);          // inside
  EXPECT_NEAR(signed_distance(V3(1.9, 0.5, 0.5), box), -0.1, 1e-12);        // near a face
}

// Feeds the monitor robot positions along x at 1 mm per tick.
class Walk {
 public:
  explicit Walk(CollisionMonitor& monitor) : monitor_(monitor) {}
  void to(std::vector<V3>& robots, std::size_t moving_robot, double x_end,
          const std::vector<MovingShape>& moving = {}) {
    const double direction = x_end > robots[moving_robot].x() ? 1.0 : -1.0;
    const int steps =
        static_cast<int>(std::lround(std::abs(x_end - robots[moving_robot].x()) / 1e-3));
    const double start = robots[moving_robot].x();
    for (int i = 1; i <= steps; ++i) {
      robots[moving_robot].x() = start + direction * 1e-3 * i;
      monitor_.observe(now_ += kTick, robots, moving);
    }
  }
  fleet::TimeNs now() const { return now_; }

 private:
  CollisionMonitor& monitor_;
  fleet::TimeNs now_ = 0;
};

TEST(CollisionMonitor, RobotPairApproachIsOneEventPerOnset) {
  CollisionMonitor monitor({{"a", 0.2}, {"b", 0.2}}, {}, {});
  std::vector<V3> robots{{0, 0, 1}, {1.0, 0, 1}};
  Walk walk(monitor);
  walk.to(robots, 1, 0.2);  // centres 0.2 apart, below 2r - 0.1 = 0.3
  ASSERT_EQ(monitor.events().size(), 1u);
  const CollisionEvent& first = monitor.events()[0];
  EXPECT_EQ(first.kind, CollisionKind::robot_robot);
  EXPECT_EQ(first.robot, "a");
  EXPECT_EQ(first.other, "b");
  EXPECT_DOUBLE_EQ(first.threshold, 0.3);
  EXPECT_LT(first.distance_at_onset, 0.3);
  EXPECT_GT(first.distance_at_onset, 0.3 - 1.5e-3);
  EXPECT_NEAR(first.min_distance, 0.2, 1e-9);
  EXPECT_FALSE(first.end.has_value());

  walk.to(robots, 1, 0.305);  // back above the threshold but inside the release margin
  EXPECT_EQ(monitor.events().size(), 1u);
  EXPECT_FALSE(monitor.events()[0].end.has_value());
  walk.to(robots, 1, 1.0);
  EXPECT_TRUE(monitor.events()[0].end.has_value());
  walk.to(robots, 1, 0.25);  // a second contact
  ASSERT_EQ(monitor.events().size(), 2u);
  EXPECT_NEAR(monitor.events()[1].min_distance, 0.25, 1e-9);

  const MonitorSummary& summary = monitor.summary();
  EXPECT_EQ(summary.robot_robot_collisions, 2);
  EXPECT_EQ(summary.collisions(), 2);
  EXPECT_NEAR(summary.min_robot_distance, 0.2, 1e-9);
  EXPECT_NEAR(summary.min_robot_gap, 0.2 - 0.4, 1e-9);
}

TEST(CollisionMonitor, RobotPairsUseEachRobotsRadius) {
  CollisionMonitor monitor({{"small", 0.1}, {"large", 0.3}}, {}, {});
  std::vector<V3> robots{{0, 0, 0}, {0.35, 0, 0}};  // above 0.4 - 0.1
  monitor.observe(0, robots, {});
  EXPECT_TRUE(monitor.events().empty());
  robots[1].x() = 0.29;
  monitor.observe(kTick, robots, {});
  ASSERT_EQ(monitor.events().size(), 1u);
  EXPECT_DOUBLE_EQ(monitor.events()[0].threshold, 0.3);
  EXPECT_EQ(monitor.events()[0].onset, kTick);
}

// Each pair's envelope is its own r_a + r_b: 0.35 m breaches a large and a small robot's (0.4),
// not two small ones' (0.2).
TEST(CollisionMonitor, EnvelopesBetweenRobotsAreEachPairsOwnRadii) {
  CollisionMonitor mixed({{"small", 0.1}, {"large", 0.3}}, {}, {});
  CollisionMonitor smalls({{"small", 0.1}, {"other", 0.1}}, {}, {});
  const std::vector<V3> robots{{0, 0, 1}, {0.35, 0, 1}};
  mixed.observe(0, robots, {});
  smalls.observe(0, robots, {});
  EXPECT_EQ(mixed.summary().robot_robot_breaches, 1);
  EXPECT_NEAR(mixed.summary().min_robot_gap, -0.05, 1e-12);
  EXPECT_EQ(smalls.summary().robot_robot_breaches, 0);
  EXPECT_NEAR(smalls.summary().min_robot_gap, 0.15, 1e-12);
}

// A multirotor over a ground robot (top at 0.4 m) is clear only above that plus its own radius;
// two ground robots are judged horizontally, whatever their centres' heights.
TEST(CollisionMonitor, AMultirotorOverAGroundRobotKeepsAboveItsTopPlusItsRadius) {
  const MonitoredRobot rover{"rover", 0.25, fleet::RobotKind::ground, 0.4};
  const MonitoredRobot flyer{"flyer", 0.1, fleet::RobotKind::multirotor, 0};
  CollisionMonitor monitor({rover, flyer}, {}, {});
  std::vector<V3> robots{{1, 1, 0.2}, {1, 1, 0.55}};
  monitor.observe(0, robots, {});  // 0.05 m above 0.4 + 0.1
  EXPECT_EQ(monitor.summary().robot_robot_breaches, 0);
  EXPECT_NEAR(monitor.summary().min_robot_gap, 0.05, 1e-12);
  robots[1].z() = 0.45;  // 0.05 m into the envelope: a breach, within the slack
  monitor.observe(kTick, robots, {});
  EXPECT_EQ(monitor.summary().robot_robot_breaches, 1);
  EXPECT_TRUE(monitor.events().empty());
  robots[1].z() = 0.3;  // 0.2 m in: a collision
  monitor.observe(2 * kTick, robots, {});
  ASSERT_EQ(monitor.events().size(), 1u);
  EXPECT_EQ(monitor.events()[0].other, "flyer");
  robots[1] = V3(1.5, 1, 0.3);  // beside it, 0.5 m off: apart however low
  monitor.observe(3 * kTick, robots, {});
  EXPECT_TRUE(monitor.events()[0].end.has_value());

  CollisionMonitor rovers({rover, {"tall", 0.25, fleet::RobotKind::ground, 1.0}}, {}, {});
  rovers.observe(0, std::vector<V3>{{1, 1, 0.2}, {1.45, 1, 0.5}}, {});
  EXPECT_EQ(rovers.summary().robot_robot_breaches, 1);
  EXPECT_NEAR(rovers.summary().min_robot_distance, 0.45, 1e-12);
}

// Moves in jumps: a multirotor crossing low over a ground robot between two observations where it
// is beside it is a collision all the same.
TEST(CollisionMonitorMoves, AMultirotorCrossingLowOverAGroundRobotIsCaught) {
  CollisionMonitor monitor({{"rover", 0.25, fleet::RobotKind::ground, 0.4}, {"flyer", 0.1}}, {},
                           {});
  const std::vector<V3> from{{1, 1, 0.2}, {0, 1, 0.3}};
  const std::vector<V3> to{{1, 1, 0.2}, {2, 1, 0.3}};
  const std::vector<V3> still(2, V3::Zero());
  monitor.observe_moves(0, {from, to, still, {}}, {});
  EXPECT_EQ(monitor.summary().robot_robot_collisions, 1);
  const std::vector<V3> high_from{{1, 1, 0.2}, {0, 1, 0.6}};
  const std::vector<V3> high_to{{1, 1, 0.2}, {2, 1, 0.6}};
  CollisionMonitor over({{"rover", 0.25, fleet::RobotKind::ground, 0.4}, {"flyer", 0.1}}, {}, {});
  over.observe_moves(0, {high_from, high_to, still, {}}, {});
  EXPECT_EQ(over.summary().robot_robot_breaches, 0);
}

struct ObstacleCase {
  const char* name;
  const char* event_name;  // how events name it
  world::Obstacle obstacle;
  double closest;  // centre-to-surface when passing at y = 0 along x
};

TEST(CollisionMonitor, RobotObstacleContactIsOneEventWithTheClosestDistance) {
  // The robot (r = 0.2, threshold 0.15) flies along x at y = 0, z = 1 past each obstacle once,
  // back, and past again: two events per obstacle it touches, none for the one it clears.
  const std::vector<ObstacleCase> cases{
      {"cylinder", "obstacles[0] (cylinder)", CylinderObstacle{{2.0, 0.4}, 0.3, 0.0, 2.0}, 0.1},
      {"box", "obstacles[0] (box)", BoxObstacle{{1.8, -1.0, 1.12}, {2.2, 1.0, 2.0}}, 0.12},
      {"sphere", "obstacles[0] (sphere)", SphereObstacle{{2.0, -0.5, 1.0}, 0.45}, 0.05},
      {"clear sphere", "obstacles[0] (sphere)", SphereObstacle{{2.0, 0.0, 1.6}, 0.4}, 0.2}};
  for (const ObstacleCase& c : cases) {
    CollisionMonitor monitor({{"cf01", 0.2}}, {c.obstacle}, {});
    std::vector<V3> robots{{0, 0, 1}};
    Walk walk(monitor);
    walk.to(robots, 0, 4.0);
    const bool touches = c.closest < 0.15;
    ASSERT_EQ(monitor.events().size(), touches ? 1u : 0u) << c.name;
    EXPECT_NEAR(monitor.summary().min_obstacle_distance, c.closest, 1e-9) << c.name;
    EXPECT_NEAR(monitor.summary().min_obstacle_gap, c.closest - 0.2, 1e-9) << c.name;
    walk.to(robots, 0, 0.0);
    EXPECT_EQ(monitor.summary().robot_obstacle_collisions, touches ? 2 : 0) << c.name;
    if (!touches) continue;
    const CollisionEvent& event = monitor.events()[0];
    EXPECT_EQ(event.kind, CollisionKind::robot_obstacle) << c.name;
    EXPECT_EQ(event.robot, "cf01");
    EXPECT_EQ(event.other, c.event_name);
    EXPECT_DOUBLE_EQ(event.threshold, 0.15);
    EXPECT_NEAR(event.min_distance, c.closest, 1e-9) << c.name;
    EXPECT_LT(event.distance_at_onset, 0.15) << c.name;
    EXPECT_TRUE(event.end.has_value()) << c.name;
  }
}

TEST(CollisionMonitor, MovingObstacleContact) {
  CollisionMonitor monitor({{"rm01", 0.2}, {"rm02", 0.2}}, {}, {"person"});
  const std::vector<V3> robots{{2, 0, 0}, {10, 10, 0}};
  ScriptedObstacleSpec spec;
  spec.id = "person";
  spec.radius = 0.25;
  spec.waypoints = {{0, 0.3, 0}, {4, 0.3, 0}};
  spec.speed = 1.0;
  const ScriptedObstacle person(spec);
  for (int ms = 0; ms <= 4000; ++ms) {
    const std::vector<MovingShape> shapes{person.shape_at(ms * 1e-3)};
    monitor.observe(ms * kTick, robots, shapes);
  }
  // It walks past rm01 once in these 4 s, 0.3 - 0.25 from its centre at the closest.
  ASSERT_EQ(monitor.events().size(), 1u);
  EXPECT_EQ(monitor.events()[0].kind, CollisionKind::robot_moving_obstacle);
  EXPECT_EQ(monitor.events()[0].other, "person");
  EXPECT_EQ(monitor.events()[0].robot, "rm01");
  EXPECT_NEAR(monitor.events()[0].min_distance, 0.05, 1e-9);
  EXPECT_NEAR(monitor.summary().min_moving_distance, 0.05, 1e-9);
  EXPECT_EQ(monitor.summary().robot_moving_collisions, 1);
}

// The envelopes touch before a collision counts: 0.366 m between r = 0.2 robots is no collision
// but a breach, and each entry into the envelope is one, however long it lasts.
TEST(CollisionMonitor, EnvelopeBreachesAreCountedPerEntryBesideCollisions) {
  CollisionMonitor monitor({{"a", 0.2}, {"b", 0.2}}, {}, {});
  std::vector<V3> robots{{0, 0, 1}, {1.0, 0, 1}};
  Walk walk(monitor);
  walk.to(robots, 1, 0.366);  // below 2r = 0.4, above 2r - 0.1
  EXPECT_EQ(monitor.summary().robot_robot_breaches, 1);
  EXPECT_EQ(monitor.summary().robot_robot_collisions, 0);
  walk.to(robots, 1, 0.405);  // out, but within the release margin: the same breach
  walk.to(robots, 1, 0.39);
  EXPECT_EQ(monitor.summary().robot_robot_breaches, 1);
  walk.to(robots, 1, 1.0);
  walk.to(robots, 1, 0.2);  // a second entry, and a collision inside it
  EXPECT_EQ(monitor.summary().robot_robot_breaches, 2);
  EXPECT_EQ(monitor.summary().robot_robot_collisions, 1);
  EXPECT_EQ(monitor.summary().breaches(), 2);
  EXPECT_NEAR(monitor.summary().min_robot_distance, 0.2, 1e-9);
}

TEST(CollisionMonitor, ObstacleAndPedestrianBreachesWithinTheRadius) {
  // Passing 0.18 from a surface (r = 0.2, collision below 0.15): a breach each, no collision.
  CollisionMonitor monitor({{"rm01", 0.2}}, {SphereObstacle{{2.0, -0.58, 1.0}, 0.4}}, {"person"});
  std::vector<V3> robots{{0, 0, 1}};
  ScriptedObstacleSpec spec;
  spec.id = "person";
  spec.radius = 0.25;
  spec.waypoints = {{3, 0.43, 1}};  // standing, 0.18 from the path with its surface
  const ScriptedObstacle person(spec);
  const std::vector<MovingShape> shapes{person.shape_at(0)};
  Walk walk(monitor);
  walk.to(robots, 0, 4.0, shapes);
  const MonitorSummary& summary = monitor.summary();
  EXPECT_EQ(summary.collisions(), 0);
  EXPECT_EQ(summary.robot_obstacle_breaches, 1);
  EXPECT_EQ(summary.robot_moving_breaches, 1);
  EXPECT_NEAR(summary.min_obstacle_gap, -0.02, 1e-9);
  EXPECT_NEAR(summary.min_moving_gap, -0.02, 1e-9);
  walk.to(robots, 0, 0.0, shapes);  // and back past both: one more each
  EXPECT_EQ(monitor.summary().robot_obstacle_breaches, 2);
  EXPECT_EQ(monitor.summary().robot_moving_breaches, 2);
}

// --- robot-person contacts ---------------------------------------------------------------------

// A robot (r = 0.2) and a person (a cylinder of radius 0.25 m, 0 to 1.8 m tall), each at a
// constant velocity from t = 0, observed every 1 ms for `seconds` with the robot's true velocity.
struct Encounter {
  V3 robot;
  V3 robot_velocity = V3::Zero();
  Eigen::Vector2d person;
  Eigen::Vector2d person_velocity = Eigen::Vector2d::Zero();
};

CollisionMonitor run_encounter(const Encounter& e, double seconds) {
  CollisionMonitor monitor({{"rm01", 0.2}}, {}, {"person"});
  const int ticks = static_cast<int>(std::lround(seconds * 1e3));
  for (int ms = 0; ms <= ticks; ++ms) {
    const double t = ms * 1e-3;
    const std::vector<V3> positions{e.robot + t * e.robot_velocity};
    const std::vector<V3> velocities{e.robot_velocity};
    const std::vector<MovingShape> person{
        CylinderObstacle{e.person + t * e.person_velocity, 0.25, 0.0, 1.8}};
    monitor.observe(ms * kTick, positions, velocities, person);
  }
  return monitor;
}

TEST(CollisionMonitor, RobotDrivingIntoAStandingPersonIsAtFault) {
  // Its centre is within r of the person's surface from x = 1 - 0.25 - 0.2 = 0.55 on (1.1 s).
  const CollisionMonitor monitor = run_encounter({{0, 0, 0.5}, {0.5, 0, 0}, {1.0, 0}}, 1.5);
  ASSERT_EQ(monitor.contacts().size(), 1u);
  const ContactEvent& contact = monitor.contacts()[0];
  EXPECT_EQ(contact.robot, "rm01");
  EXPECT_EQ(contact.other, "person");
  EXPECT_GE(contact.onset, 1100 * kTick);  // the first sample past x = 0.55, give or take rounding
  EXPECT_LE(contact.onset, 1101 * kTick);
  EXPECT_NEAR(contact.approach_speed, 0.5, 1e-6);
  EXPECT_TRUE(contact.at_fault);
  EXPECT_FALSE(contact.end.has_value());
  const MonitorSummary& summary = monitor.summary();
  EXPECT_EQ(summary.robot_moving_contacts, 1);
  EXPECT_EQ(summary.robot_moving_at_fault_contacts, 1);
  EXPECT_EQ(summary.robot_moving_breaches, 1);  // the same episode
  EXPECT_EQ(summary.robot_moving_collisions, 1);
}

TEST(CollisionMonitor, PersonWalkingIntoAStoppedRobotIsNotTheRobotsFault) {
  const CollisionMonitor monitor = run_encounter({{0, 0, 0.5}, V3::Zero(), {1.5, 0}, {-1, 0}}, 1.2);
  ASSERT_EQ(monitor.contacts().size(), 1u);
  EXPECT_DOUBLE_EQ(monitor.contacts()[0].approach_speed, 0.0);
  EXPECT_FALSE(monitor.contacts()[0].at_fault);
  EXPECT_EQ(monitor.summary().robot_moving_contacts, 1);
  EXPECT_EQ(monitor.summary().robot_moving_at_fault_contacts, 0);
  EXPECT_EQ(monitor.summary().robot_moving_collisions, 1);  // a collision, but the person's
}

TEST(CollisionMonitor, RobotCaughtFromBehindWhileMovingAwayIsNotAtFault) {
  // The person (1.2 m/s) gains 0.7 m/s on the robot driving away from it at 0.5 m/s.
  const CollisionMonitor monitor =
      run_encounter({{0, 0, 0.5}, {0.5, 0, 0}, {-1.0, 0}, {1.2, 0}}, 1.0);
  ASSERT_EQ(monitor.contacts().size(), 1u);
  EXPECT_NEAR(monitor.contacts()[0].approach_speed, -0.5, 1e-6);
  EXPECT_FALSE(monitor.contacts()[0].at_fault);
  EXPECT_EQ(monitor.summary().robot_moving_at_fault_contacts, 0);
}

TEST(CollisionMonitor, RobotSlidingTangentiallyPastAPersonIsNotAtFault) {
  // Along y at 0.5 m/s, its centre passing 0.4499 m from the axis: inside the envelope (gap
  // -0.1 mm) only near the closest point, where it moves almost along the surface.
  const CollisionMonitor monitor =
      run_encounter({{0.4499, -1.0, 0.5}, {0, 0.5, 0}, {0.0, 0.0}}, 4.0);
  ASSERT_EQ(monitor.contacts().size(), 1u);
  const ContactEvent& contact = monitor.contacts()[0];
  // At the onset y = -sqrt(0.45^2 - 0.4499^2) = -9.5 mm: 0.5 * 0.0095 / 0.45 = 0.011 m/s in.
  EXPECT_GT(contact.approach_speed, 0.0);
  EXPECT_LT(contact.approach_speed, 0.02);
  EXPECT_FALSE(contact.at_fault);
  EXPECT_TRUE(contact.end.has_value());
  EXPECT_EQ(monitor.summary().robot_moving_collisions, 0);
}

TEST(CollisionMonitor, ApproachIsTowardsTheNearestPointOfThePersonNotOnlyItsAxis) {
  // A multirotor coming down at 0.5 m/s onto a person's head (1.8 m): straight towards the
  // nearest surface point, although not towards the axis horizontally.
  const CollisionMonitor monitor = run_encounter({{0, 0, 2.5}, {0, 0, -0.5}, {0.0, 0.0}}, 1.2);
  ASSERT_EQ(monitor.contacts().size(), 1u);
  EXPECT_NEAR(monitor.contacts()[0].approach_speed, 0.5, 1e-6);
  EXPECT_TRUE(monitor.contacts()[0].at_fault);
}

TEST(CollisionMonitor, GrazingAcrossTheReleaseMarginIsOneContact) {
  // Positions only, 1 mm per 1 ms: the velocity is differenced from them (1 m/s towards it).
  CollisionMonitor monitor({{"rm01", 0.2}}, {}, {"person"});
  const std::vector<MovingShape> person{CylinderObstacle{{1.0, 0.0}, 0.25, 0.0, 1.8}};
  std::vector<V3> robots{{0, 0, 0.5}};
  Walk walk(monitor);
  walk.to(robots, 0, 0.555, person);  // gap -5 mm
  walk.to(robots, 0, 0.545, person);  // gap +5 mm: out, but within the release margin
  walk.to(robots, 0, 0.553, person);  // and in again: the same contact
  ASSERT_EQ(monitor.contacts().size(), 1u);
  EXPECT_NEAR(monitor.contacts()[0].approach_speed, 1.0, 1e-6);
  EXPECT_TRUE(monitor.contacts()[0].at_fault);
  EXPECT_FALSE(monitor.contacts()[0].end.has_value());
  walk.to(robots, 0, 0.5, person);  // 5 cm out: it ends
  EXPECT_TRUE(monitor.contacts()[0].end.has_value());
  walk.to(robots, 0, 0.56, person);  // a second entry, a second contact
  EXPECT_EQ(monitor.summary().robot_moving_contacts, 2);
  EXPECT_EQ(monitor.summary().robot_moving_at_fault_contacts, 2);
  EXPECT_EQ(monitor.summary().robot_moving_breaches, 2);
}

TEST(CollisionMonitor, OneContactMayHoldSeveralCollisions) {
  // Collisions end 1 cm above r - 0.05, contacts 1 cm above r: in and out of the collision
  // threshold without leaving the envelope is two collisions in one contact, so contacts are not
  // bounded below by collisions; a collision always lies inside a contact.
  CollisionMonitor monitor({{"rm01", 0.2}}, {}, {"person"});
  const std::vector<MovingShape> person{CylinderObstacle{{1.0, 0.0}, 0.25, 0.0, 1.8}};
  std::vector<V3> robots{{0, 0, 0.5}};
  Walk walk(monitor);
  walk.to(robots, 0, 0.61, person);  // 0.14 from the surface: below r - 0.05
  walk.to(robots, 0, 0.58, person);  // 0.17: the collision ends, the contact goes on
  walk.to(robots, 0, 0.61, person);
  EXPECT_EQ(monitor.summary().robot_moving_collisions, 2);
  EXPECT_EQ(monitor.summary().robot_moving_contacts, 1);
}

TEST(CollisionMonitor, AtFaultThresholdIsAParameter) {
  CollisionThresholds strict;
  strict.at_fault_approach_speed = 0.6;
  CollisionMonitor monitor({{"rm01", 0.2}}, {}, {"person"}, strict);
  const std::vector<V3> velocities{{0.5, 0, 0}};
  const std::vector<MovingShape> person{CylinderObstacle{{1.0, 0.0}, 0.25, 0.0, 1.8}};
  monitor.observe(0, std::vector<V3>{{0.56, 0, 0.5}}, velocities, person);
  ASSERT_EQ(monitor.contacts().size(), 1u);
  EXPECT_NEAR(monitor.contacts()[0].approach_speed, 0.5, 1e-6);
  EXPECT_FALSE(monitor.contacts()[0].at_fault);  // 0.5 m/s is below this threshold
}

TEST(CollisionMonitor, NonFiniteVelocityIsNotCountedAsApproach) {
  CollisionMonitor monitor({{"rm01", 0.2}}, {}, {"person"});
  const double nan = std::nan("");
  const std::vector<V3> velocities{{nan, 0, 0}};
  const std::vector<MovingShape> person{CylinderObstacle{{1.0, 0.0}, 0.25, 0.0, 1.8}};
  monitor.observe(0, std::vector<V3>{{0.56, 0, 0.5}}, velocities, person);
  ASSERT_EQ(monitor.contacts().size(), 1u);
  EXPECT_DOUBLE_EQ(monitor.contacts()[0].approach_speed, 0.0);
  EXPECT_FALSE(monitor.contacts()[0].at_fault);
}

TEST(CollisionMonitor, MismatchedCountsAreRejected) {
  CollisionMonitor monitor({{"a", 0.2}}, {}, {});
  const std::vector<V3> two{{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(monitor.observe(0, two, {}), std::invalid_argument);
  const std::vector<V3> one{{0, 0, 0}};
  EXPECT_THROW(monitor.observe(0, one, two, {}), std::invalid_argument);  // velocities
}

// --- moves (the loop benchmark's option) ------------------------------------------------------

// Robot pairs are judged on the moves between observations (the planner's swept distance), not
// only at their ends: two robots that swap places in one move collide although both ends are 1 m
// apart; the commanded move, when given, is measured at the onset too.
TEST(CollisionMonitorMoves, PairsAreJudgedOnTheMoveBetweenObservations) {
  CollisionMonitor monitor({{"a", 0.2}, {"b", 0.2}}, {}, {});
  const std::vector<V3> from{{2, 2, 1}, {3, 2, 1}}, swapped{{3, 2, 1}, {2, 2, 1}};
  const std::vector<V3> at_rest(2, V3::Zero());
  monitor.observe_moves(kTick, {from, swapped, at_rest, swapped}, {});
  EXPECT_EQ(monitor.summary().robot_robot_collisions, 1);
  EXPECT_NEAR(monitor.summary().min_robot_distance, 0.0, 1e-12);
  ASSERT_EQ(monitor.events().size(), 1u);
  ASSERT_TRUE(monitor.events()[0].commanded_distance);  // the plan swapped them too
  EXPECT_NEAR(*monitor.events()[0].commanded_distance, 0.0, 1e-12);

  // Side by side and parallel, the pair keeps its 1 m throughout; without a commanded move,
  // nothing is measured for it.
  CollisionMonitor parallel({{"a", 0.2}, {"b", 0.2}}, {}, {});
  const std::vector<V3> lifted{{2, 2.5, 1}, {3, 2.5, 1}};
  parallel.observe_moves(kTick, {from, lifted, at_rest, {}}, {});
  EXPECT_EQ(parallel.summary().robot_robot_collisions, 0);
  EXPECT_NEAR(parallel.summary().min_robot_distance, 1.0, 1e-12);

  // Observed at the ends alone, the swap is never seen.
  CollisionMonitor instants({{"a", 0.2}, {"b", 0.2}}, {}, {});
  instants.observe(kTick, from, {});
  instants.observe(2 * kTick, swapped, {});
  EXPECT_EQ(instants.summary().robot_robot_collisions, 0);
}

// A move through a pole collides although both its ends keep clear of it.
TEST(CollisionMonitorMoves, StaticObstaclesAreJudgedOnTheWholeMove) {
  const std::vector<world::Obstacle> pole{CylinderObstacle{{3, 3}, 0.2, 0, 2}};
  const std::vector<V3> from{{2.5, 3, 1}}, to{{3.5, 3, 1}}, still{V3::Zero()};
  const std::vector<V3> around{{2.5, 4, 1}};  // 0.3 m from the pole throughout
  CollisionMonitor monitor({{"a", 0.2}}, pole, {});
  monitor.observe_moves(kTick, {from, to, still, around}, {});
  EXPECT_EQ(monitor.summary().robot_obstacle_collisions, 1);
  EXPECT_EQ(monitor.summary().robot_obstacle_breaches, 1);
  EXPECT_NEAR(monitor.summary().min_obstacle_distance, 0.0, 1e-12);
  ASSERT_EQ(monitor.events().size(), 1u);
  ASSERT_TRUE(monitor.events()[0].commanded_distance);  // the commanded move went round it
  EXPECT_GT(*monitor.events()[0].commanded_distance, 0.2);

  CollisionMonitor instants({{"a", 0.2}}, pole, {});
  instants.observe(kTick, from, {});
  instants.observe(2 * kTick, to, {});
  EXPECT_EQ(instants.summary().robot_obstacle_collisions, 0);
  EXPECT_NEAR(instants.summary().min_obstacle_distance, 0.3, 1e-12);
}

// A person is judged at the move's end, the contact's fault by the velocities given.
TEST(CollisionMonitorMoves, PeopleAreJudgedAtTheEndByTheGivenVelocities) {
  const std::vector<MovingShape> person{CylinderObstacle{{3, 3}, 0.25, 0, 1.8}};
  const std::vector<V3> from{{2.3, 3, 1}}, to{{2.6, 3, 1}};
  for (const double speed : {0.5, 0.0}) {
    CollisionMonitor monitor({{"a", 0.2}}, {}, {"p"});
    const std::vector<V3> velocity{{speed, 0, 0}};
    monitor.observe_moves(kTick, {from, to, velocity, {}}, person);
    EXPECT_NEAR(monitor.summary().min_moving_distance, 0.15, 1e-12) << speed;
    EXPECT_EQ(monitor.summary().robot_moving_contacts, 1) << speed;
    EXPECT_EQ(monitor.summary().robot_moving_at_fault_contacts, speed > 0.1 ? 1 : 0) << speed;
  }
}

TEST(CollisionMonitorMoves, MismatchedCountsAreRejected) {
  CollisionMonitor monitor({{"a", 0.2}}, {}, {});
  const std::vector<V3> one{{0, 0, 0}}, two{{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(monitor.observe_moves(0, {two, one, one, {}}, {}), std::invalid_argument);
  EXPECT_THROW(monitor.observe_moves(0, {{}, one, one, {}}, {}), std::invalid_argument);
  EXPECT_THROW(monitor.observe_moves(0, {one, one, one, two}, {}), std::invalid_argument);
  EXPECT_NO_THROW(monitor.observe_moves(0, {one, one, one, one}, {}));
}

// --- scripted obstacles -------------------------------------------------------------------------

TEST(ScriptedObstacle, WalksTheLoopAtConstantSpeed) {
  ScriptedObstacleSpec spec;
  spec.id = "p";
  spec.kind = MovingShapeKind::cylinder;
  spec.waypoints = {{0, 0, 5}, {2, 0, 0}, {2, 2, 0}};  // z ignored for a cylinder
  spec.speed = 0.5;
  const ScriptedObstacle walker(spec);
  const double loop = 4.0 + std::sqrt(8.0);
  EXPECT_NEAR((walker.centre_at(0.0) - V3(0, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((walker.centre_at(2.0) - V3(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((walker.centre_at(6.0) - V3(2, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((walker.velocity_at(6.0) - V3(0, 0.5, 0)).norm(), 0.0, 1e-12);
  // Back from the last waypoint to the first, then around again.
  EXPECT_NEAR((walker.centre_at((4.0 + std::sqrt(2.0)) / 0.5) - V3(1, 1, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((walker.centre_at(loop / 0.5 + 2.0) - V3(1, 0, 0)).norm(), 0.0, 1e-9);

  const auto shape = std::get<CylinderObstacle>(walker.shape_at(2.0));
  EXPECT_DOUBLE_EQ(shape.radius, 0.25);
  EXPECT_DOUBLE_EQ(shape.z_max, 1.8);
  const MovingObstacleSighting published = walker.sighting_at(2.0);
  EXPECT_EQ(published.id, "p");
  EXPECT_NEAR((published.velocity - V3(0.5, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(ScriptedObstacle, SpheresKeepTheirHeightAndOneWaypointStands) {
  ScriptedObstacleSpec spec;
  spec.id = "ball";
  spec.kind = MovingShapeKind::sphere;
  spec.radius = 0.1;
  spec.waypoints = {{0, 0, 1}, {0, 0, 2}};
  const ScriptedObstacle ball(spec);
  EXPECT_NEAR(std::get<SphereObstacle>(ball.shape_at(0.5)).center.z(), 1.5, 1e-12);
  EXPECT_NEAR(std::get<SphereObstacle>(ball.shape_at(1.5)).center.z(), 1.5, 1e-12);

  spec.waypoints = {{3, 3, 1}};
  const ScriptedObstacle standing(spec);
  EXPECT_EQ(standing.centre_at(10.0), V3(3, 3, 1));
  EXPECT_EQ(standing.velocity_at(10.0), V3::Zero());

  spec.waypoints.clear();
  EXPECT_THROW(ScriptedObstacle{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim
