// The safety filter on ideal double integrators: robots, walls and people, with commands that
// would collide, must keep their envelopes (2r, r) and stop for people.
#include "control_agents/safety_filter.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "control_agents/braking_barriers.hpp"
#include "control_agents/safety_scene.hpp"

namespace lf::control {
namespace {

constexpr double kDt = 0.01;
constexpr double kRadius = 0.2;

// The filter's response lag: every robot here realises its commands through it, as a first-order
// lag (a ground robot's wheels, a multirotor's attitude), as the filter assumes.
constexpr double kLag = 0.1;

struct Body {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // the acceleration, following the commands
};

// One control step; `lag` 0 for a robot that realises each command at once.
void integrate(Body& body, const Eigen::Vector3d& command, double lag = kLag) {
  body.a += (command - body.a) * (lag > 0 ? std::min(1.0, kDt / lag) : 1.0);
  body.p += body.v * kDt + 0.5 * body.a * kDt * kDt;
  body.v += body.a * kDt;
}

// A proportional-derivative command towards `goal` at up to 1 m/s, as a tracking controller
// would give, careless of everything else.
Eigen::Vector3d careless(const Body& body, const Eigen::Vector3d& goal) {
  Eigen::Vector3d wanted = goal - body.p;
  if (wanted.norm() > 1) wanted.normalize();
  return 4 * (wanted - body.v);
}

TEST(SafetyFilter, LeavesACommandFarFromEverythingUnchanged) {
  SafetyFilter filter(multirotor_safety_options(), false);
  const std::vector<SafetyObject> objects = {
      {SafetyObjectKind::robot, Eigen::Vector3d(2, 0, 0), Eigen::Vector3d::Zero(), 0.4, 0}};
  const SafetyOutcome out = filter.filter(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0.5, 0),
                                          Eigen::Vector3d(0.3, 0.2, 0.1), objects, kDt);
  EXPECT_EQ(out.mode, SafetyMode::unchanged);
  EXPECT_NEAR((out.acceleration - Eigen::Vector3d(0.3, 0.2, 0.1)).norm(), 0, 1e-12);
}

TEST(SafetyFilter, KeepsTheCommandWithinTheAccelerationLimits) {
  SafetyFilter filter(ground_safety_options(), true);
  const SafetyOutcome out = filter.filter(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d(10, -10, 3), {}, kDt);
  EXPECT_LE(out.acceleration.norm(), ground_safety_options().horizontal_limit + 1e-9);
  EXPECT_EQ(out.acceleration.z(), 0);
}

// Through the lag, closing in for that long before braking bites, the pair must keep 2r; and so
// must two robots that realise their commands at once, faster than the filter assumes.
TEST(SafetyFilter, TwoRobotsDrivenHeadOnKeepTwoRadii) {
  const SafetyOptions options = ground_safety_options();
  for (const double lag : {kLag, 0.0}) {
    SafetyFilter a_filter(options, true), b_filter(options, true);
    Body a{{0, 0, 0}, {1, 0, 0}}, b{{3, 0.05, 0}, {-1, 0, 0}};
    double closest = 10;
    for (int k = 0; k < 600; ++k) {
      const SafetyObject b_seen{SafetyObjectKind::robot, b.p, b.v, 2 * kRadius, options.braking};
      const SafetyObject a_seen{SafetyObjectKind::robot, a.p, a.v, 2 * kRadius, options.braking};
      const Eigen::Vector3d a_cmd =
          a_filter.filter(a.p, a.v, careless(a, {4, 0, 0}), std::span(&b_seen, 1), kDt)
              .acceleration;
      const Eigen::Vector3d b_cmd =
          b_filter.filter(b.p, b.v, careless(b, {-1, 0, 0}), std::span(&a_seen, 1), kDt)
              .acceleration;
      integrate(a, a_cmd, lag);
      integrate(b, b_cmd, lag);
      closest = std::min(closest, (a.p - b.p).norm());
    }
    // Each command is held for a 10 ms step: sliding round each other, they may close in by a
    // few millimetres more than the barrier allows.
    EXPECT_GE(closest, 2 * kRadius - options.robot_tolerance - 0.005) << "lag " << lag;
    EXPECT_LT(closest, 2 * kRadius + 0.2) << "they should come close, not stop far apart";
  }
}

// A robot driven at another that cannot give way (held against a wall, it cannot take its share
// of the braking) must do all of it: the pair keeps 2r.
TEST(SafetyFilter, ARobotDrivenAtAPinnedRobotStopsBeforeIt) {
  for (const bool planar : {true, false})
    for (const double lag : {kLag, 0.0}) {
      const SafetyOptions options = planar ? ground_safety_options() : multirotor_safety_options();
      SafetyFilter mover_filter(options, planar), pinned_filter(options, planar);
      Body mover{{2.5, 0, 0}, {-1, 0, 0}}, pinned{{kRadius + 0.01, 0, 0}, {}};
      const Eigen::Vector3d hold = pinned.p;
      double closest = 10;
      for (int k = 0; k < 600; ++k) {
        const std::vector<SafetyObject> pinned_sees = {
            {SafetyObjectKind::robot, mover.p, mover.v, 2 * kRadius, options.braking},
            {SafetyObjectKind::surface, Eigen::Vector3d(0, pinned.p.y(), pinned.p.z()),
             Eigen::Vector3d::Zero(), kRadius, 0, true}};
        const SafetyObject mover_sees{SafetyObjectKind::robot, pinned.p, pinned.v, 2 * kRadius,
                                      options.braking};
        const Eigen::Vector3d mover_cmd = mover_filter
                                              .filter(mover.p, mover.v, careless(mover, {-1, 0, 0}),
                                                      std::span(&mover_sees, 1), kDt)
                                              .acceleration;
        const Eigen::Vector3d pinned_cmd =
            pinned_filter.filter(pinned.p, pinned.v, careless(pinned, hold), pinned_sees, kDt)
                .acceleration;
        integrate(mover, mover_cmd, lag);
        integrate(pinned, pinned_cmd, lag);
        closest = std::min(closest, (mover.p - pinned.p).norm());
      }
      // As head-on, the commands are held for 10 ms steps.
      EXPECT_GE(closest, 2 * kRadius - options.robot_tolerance - 0.005)
          << (planar ? "ground" : "multirotor") << ", lag " << lag << ": " << closest;
    }
}

TEST(SafetyFilter, ARobotDrivenAtAWallStopsBeforeIt) {
  SafetyFilter filter(multirotor_safety_options(), false);
  Body robot{{0, 0, 1}, {1.5, 0, 0}};
  double closest = 10;
  for (int k = 0; k < 400; ++k) {
    const SafetyObject wall{SafetyObjectKind::surface,
                            Eigen::Vector3d(2, robot.p.y(), robot.p.z()),
                            Eigen::Vector3d::Zero(),
                            kRadius,
                            0,
                            true};
    integrate(robot,
              filter.filter(robot.p, robot.v, careless(robot, {5, 0, 1}), std::span(&wall, 1), kDt)
                  .acceleration);
    closest = std::min(closest, 2 - robot.p.x());
  }
  // The barrier holds in continuous time; 10 ms steps overshoot by a few millimetres.
  EXPECT_GE(closest, kRadius - multirotor_safety_options().surface_tolerance - 0.005);
  EXPECT_LT(robot.v.norm(), 0.05);
}

// A multirotor descending towards a pole, driven on past it: across the pole's upright axis it
// keeps r from the pole's surface. Taking the axis point at its height as fixed, the height it
// loses while braking would count as clearance, and it would fly into the pole.
TEST(SafetyFilter, ARobotDescendingTowardsAPoleStopsBeforeIt) {
  for (const bool upright : {true, false}) {
    SafetyFilter filter(multirotor_safety_options(), false);
    Body robot{{1.2, 0.05, 1.6}, {-0.7, 0, -0.6}};
    constexpr double kPole = 0.2;  // the pole's radius, on the z axis
    double closest = 10;
    for (int k = 0; k < 300; ++k) {
      SafetyObject pole{SafetyObjectKind::surface, Eigen::Vector3d(0, 0, robot.p.z()),
                        Eigen::Vector3d::Zero(), kRadius + kPole};
      pole.upright_axis = upright;
      integrate(robot, filter
                           .filter(robot.p, robot.v, careless(robot, {-1.5, 0.05, -0.2}),
                                   std::span(&pole, 1), kDt)
                           .acceleration);
      closest = std::min(closest, robot.p.head<2>().norm() - kPole);
    }
    const double floor = kRadius - multirotor_safety_options().surface_tolerance - 0.005;
    if (upright)
      EXPECT_GE(closest, floor);
    else
      EXPECT_LT(closest, floor) << "a fixed point should have let it in";
  }
}

// A robot that finds itself inside an envelope (tracking error, a push) is asked to get back out
// at what it can do, not to brake where it is for good: one 5 cm inside a pole's, and a pair
// 10 cm inside each other's, each told to hold where it is.
TEST(SafetyFilter, ARobotInsideAnEnvelopeGetsBackOut) {
  SafetyFilter filter(multirotor_safety_options(), false);
  Body robot{{0.35, 0, 1}, {0, 0, 0}};
  const Eigen::Vector3d pole_axis(0, 0, 1);
  const Eigen::Vector3d home = robot.p;
  for (int k = 0; k < 300; ++k) {
    const SafetyObject pole{SafetyObjectKind::surface, Eigen::Vector3d(0, 0, robot.p.z()),
                            Eigen::Vector3d::Zero(), kRadius + 0.2, 0};
    const SafetyOutcome out =
        filter.filter(robot.p, robot.v, careless(robot, home), std::span(&pole, 1), kDt);
    ASSERT_NE(out.mode, SafetyMode::braking) << "step " << k;
    integrate(robot, out.acceleration);
  }
  const double tolerance = multirotor_safety_options().surface_tolerance;
  EXPECT_GE((robot.p - pole_axis).head<2>().norm(), kRadius + 0.2 - tolerance - 0.005);

  std::array<Body, 2> pair{Body{{0, 0, 1}, {}}, Body{{0.3, 0, 1}, {}}};
  std::array<SafetyFilter, 2> filters{SafetyFilter(multirotor_safety_options(), false),
                                      SafetyFilter(multirotor_safety_options(), false)};
  const std::array<Eigen::Vector3d, 2> homes{pair[0].p, pair[1].p};
  for (int k = 0; k < 300; ++k) {
    std::array<Eigen::Vector3d, 2> commands;
    for (int i = 0; i < 2; ++i) {
      const Body& other = pair[1 - i];
      const SafetyObject seen{SafetyObjectKind::robot, other.p, other.v, 2 * kRadius, 3.5};
      const SafetyOutcome out = filters[i].filter(pair[i].p, pair[i].v, careless(pair[i], homes[i]),
                                                  std::span(&seen, 1), kDt);
      ASSERT_NE(out.mode, SafetyMode::braking) << "robot " << i << ", step " << k;
      commands[i] = out.acceleration;
    }
    for (int i = 0; i < 2; ++i) integrate(pair[i], commands[i]);
  }
  EXPECT_GE((pair[0].p - pair[1].p).norm(),
            2 * kRadius - multirotor_safety_options().robot_tolerance - 0.01);
}

// A person walks at `person_speed` along -x through where the robot wants to go; the robot must
// not be moving towards them (above 0.1 m/s) when they touch.
double approach_speed_at_contact(double person_speed, const Eigen::Vector3d& robot_goal) {
  SafetyFilter filter(ground_safety_options(), true);
  Body robot{{0, 0, 0}, {0, 0, 0}};
  Body person{{4, 0.1, 0}, {-person_speed, 0, 0}};
  const double person_radius = 0.25;
  double worst = -1;
  bool touching = false;
  for (int k = 0; k < 800; ++k) {
    const SafetyObject seen{SafetyObjectKind::person, person.p, person.v, kRadius + person_radius,
                            0};
    integrate(robot,
              filter.filter(robot.p, robot.v, careless(robot, robot_goal), std::span(&seen, 1), kDt)
                  .acceleration);
    integrate(person, Eigen::Vector3d::Zero());
    const Eigen::Vector3d to_person = person.p - robot.p;
    const bool touch = to_person.norm() < kRadius + person_radius;
    if (touch && !touching) worst = std::max(worst, robot.v.dot(to_person.normalized()));
    touching = touch;
  }
  return worst;
}

TEST(SafetyFilter, ARobotIsStoppedWhenAPersonWalksIntoIt) {
  for (double speed : {0.5, 1.0, 1.5, 2.0}) {
    EXPECT_LE(approach_speed_at_contact(speed, {5, 0, 0}), 0.1) << "person at " << speed;
  }
}

// A robot follows a person who walks away at 0.8 m/s towards its goal beyond them; the person
// turns back at once at `turn_s` and walks at the robot. The robot's acceleration follows its
// command through the response lag. Returns the robot's speed towards them when they first
// touch (-1 without a touch).
double approach_speed_after_a_turn(const SafetyOptions& options, double turn_s) {
  SafetyFilter filter(options, true);
  Body robot{{0, 0, 0}, {0, 0, 0}};
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Body person{{1.2, 0, 0}, {0.8, 0, 0}};
  const double person_radius = 0.25;
  for (int k = 0; k < 800; ++k) {
    if (k == static_cast<int>(turn_s / kDt)) person.v = -person.v;
    const SafetyObject seen{SafetyObjectKind::person, person.p, person.v, kRadius + person_radius,
                            0};
    const Eigen::Vector3d command =
        filter.filter(robot.p, robot.v, careless(robot, {8, 0, 0}), std::span(&seen, 1), kDt)
            .acceleration;
    acceleration += (command - acceleration) * (kDt / options.response_lag);
    integrate(robot, acceleration);
    integrate(person, Eigen::Vector3d::Zero());
    const Eigen::Vector3d to_person = person.p - robot.p;
    if (to_person.norm() < kRadius + person_radius) return robot.v.dot(to_person.normalized());
  }
  return -1;
}

TEST(SafetyFilter, ARobotFollowingAPersonIsStoppedWhenTheyTurnBackAtOnce) {
  SafetyOptions options = ground_safety_options();
  options.person_turns_at_once = true;
  double worst_gradual = -1;
  for (double turn_s = 0.5; turn_s < 4; turn_s += 0.25) {
    EXPECT_LE(approach_speed_after_a_turn(options, turn_s), 0.1) << "turning at " << turn_s;
    SafetyOptions gradual = options;
    gradual.person_turns_at_once = false;
    worst_gradual = std::max(worst_gradual, approach_speed_after_a_turn(gradual, turn_s));
  }
  // Assuming people turn within their acceleration, the robot follows too close for such a turn.
  EXPECT_GT(worst_gradual, 0.1);
}

// A robot far behind its reference is commanded flat out; it flies no faster than max_speed, and
// may still brake at once.
TEST(SafetyFilter, ARobotRacingAfterItsReferenceKeepsToTheSpeedLimit) {
  SafetyOptions options = multirotor_safety_options();
  options.max_speed = 1.25;
  SafetyFilter filter(options, false);
  Body robot{{0, 0, 1}, {0, 0, 0}};
  double fastest = 0;
  for (int k = 0; k < 300; ++k) {
    integrate(robot,
              filter.filter(robot.p, robot.v, Eigen::Vector3d(3, 1, 0), {}, kDt).acceleration);
    fastest = std::max(fastest, robot.v.norm());
  }
  EXPECT_LE(fastest, 1.25 + 1e-6);
  EXPECT_GT(fastest, 1.2);
  const Eigen::Vector3d brake = -3 * robot.v.normalized();
  const SafetyOutcome braking = filter.filter(robot.p, robot.v, brake, {}, kDt);
  EXPECT_EQ(braking.mode, SafetyMode::unchanged);
  options.max_speed = -1;
  EXPECT_NE(SafetyFilter::problem(options, false).find("max_speed"), std::string::npos);
}

TEST(SafetyFilter, BrakesWhenNothingSatisfiesTheBarriers) {
  SafetyFilter filter(ground_safety_options(), true);
  // Walls on both sides closer than r: each asks to be left faster than the limits allow.
  const std::vector<SafetyObject> walls = {{SafetyObjectKind::surface, Eigen::Vector3d(0.1, 0, 0),
                                            Eigen::Vector3d::Zero(), kRadius, 0, true},
                                           {SafetyObjectKind::surface, Eigen::Vector3d(-0.1, 0, 0),
                                            Eigen::Vector3d::Zero(), kRadius, 0, true}};
  const SafetyOutcome out = filter.filter(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0.8, 0),
                                          Eigen::Vector3d(1, 1, 0), walls, kDt);
  EXPECT_EQ(out.mode, SafetyMode::braking);
  EXPECT_LT(out.acceleration.y(), -1);
  EXPECT_NEAR(out.acceleration.x(), 0, 1e-12);
}

// Eight robots in a 3 x 3 m room, each driven at random goals with no care for the others, all
// filtered with the scene as the agents build it: no pair collides (2r - 0.1, lf-sim's line) and
// nobody comes within r of a wall. (Pressed from all sides, robots often fall back on braking
// here: every command of this crowd drives it into the others.)
TEST(SafetyFilter, ACrowdDrivenAtRandomKeepsItsEnvelopes) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.4, 2.6);
  constexpr int kRobots = 8;
  std::vector<Body> bodies(kRobots);
  std::vector<Eigen::Vector3d> goals(kRobots);
  for (int i = 0; i < kRobots; ++i) {
    bodies[i].p = Eigen::Vector3d(0.5 + 0.65 * (i % 4), 0.8 + 1.4 * (i / 4), 0);
    goals[i] = Eigen::Vector3d(coordinate(random), coordinate(random), 0);
  }
  std::vector<SafetyFilter> filters(kRobots, SafetyFilter(ground_safety_options(), true));
  SafetyScene scene;
  double closest_pair = 10, closest_wall = 10;
  std::array<int, 5> modes{};
  for (int k = 0; k < 3000; ++k) {
    if (k % 300 == 0)
      for (auto& goal : goals) goal = Eigen::Vector3d(coordinate(random), coordinate(random), 0);
    std::vector<NeighbourState> states;
    for (int i = 0; i < kRobots; ++i)
      states.push_back({std::to_string(i), 0, bodies[i].p, bodies[i].v, kRadius, 1.8, 0});
    std::vector<Eigen::Vector3d> commands(kRobots);
    for (int i = 0; i < kRobots; ++i) {
      const Eigen::Vector3d& p = bodies[i].p;
      std::vector<SafetyObject> walls;
      for (const Eigen::Vector3d& wall :
           {Eigen::Vector3d(0, p.y(), 0), Eigen::Vector3d(3, p.y(), 0),
            Eigen::Vector3d(p.x(), 0, 0), Eigen::Vector3d(p.x(), 3, 0)})
        walls.push_back(
            {SafetyObjectKind::surface, wall, Eigen::Vector3d::Zero(), kRadius, 0, true});
      const auto objects = scene.build(std::to_string(i), p, kRadius, 0, states, {}, walls);
      const SafetyOutcome out =
          filters[i].filter(p, bodies[i].v, careless(bodies[i], goals[i]), objects, kDt);
      commands[i] = out.acceleration;
      ++modes[static_cast<int>(out.mode)];
    }
    for (int i = 0; i < kRobots; ++i) {
      integrate(bodies[i], commands[i]);
      const Eigen::Vector3d& p = bodies[i].p;
      closest_wall = std::min({closest_wall, p.x(), p.y(), 3 - p.x(), 3 - p.y()});
      for (int j = 0; j < i; ++j) closest_pair = std::min(closest_pair, (p - bodies[j].p).norm());
    }
  }
  // Each pair keeps its barrier only while both can do their share; pressed from all sides a
  // robot may give way into its envelope, but not as far as the ground truth's collision line.
  EXPECT_GE(closest_pair, 2 * kRadius - 0.1);
  EXPECT_GE(closest_wall, kRadius);
  EXPECT_GT(modes[static_cast<int>(SafetyMode::adjusted)], 100) << "the crowd should meet";
}

TEST(SafetyScene, CarriesPeopleForwardAndGrowsTheirClearance) {
  SafetyScene scene({.max_extrapolation = 1.0, .person_acceleration = 2.0});
  fleet::ObstacleState person;
  person.id = "p";
  person.shape = fleet::ObstacleShape::cylinder;
  person.center = Eigen::Vector3d(2, 0, 0);
  person.velocity = Eigen::Vector3d(-1, 0, 0);
  person.radius = 0.25;
  person.z_min = 0;
  person.z_max = 1.8;
  person.stamp = 0;
  const auto objects = scene.build("r", Eigen::Vector3d(0, 0, 0.5), kRadius,
                                   fleet::nanoseconds(0.2), {}, std::span(&person, 1), {});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].kind, SafetyObjectKind::person);
  EXPECT_NEAR((objects[0].point - Eigen::Vector3d(1.8, 0, 0.5)).norm(), 0, 1e-12);
  EXPECT_NEAR(objects[0].clearance, kRadius + 0.25 + 0.5 * 2.0 * 0.04, 1e-12);
}

// A blind robot reports where its dead reckoning puts it and how far off that may be: the others
// keep that much farther from it, on top of the pair's radii and what its state's age allows.
TEST(SafetyScene, KeepsABlindRobotsUncertaintyFartherFromIt) {
  SafetyScene scene({.max_extrapolation = 1.0, .person_acceleration = 2.0});
  const std::vector<NeighbourState> neighbours = {
      {"seen", 0, Eigen::Vector3d(1, 0, 0.5), Eigen::Vector3d::Zero(), kRadius, 3.5, 2.0, 0},
      {"blind", 0, Eigen::Vector3d(-1, 0, 0.5), Eigen::Vector3d::Zero(), kRadius, 3.5, 2.0, 0.3}};
  const auto objects = scene.build("r", Eigen::Vector3d(0, 0, 0.5), kRadius,
                                   fleet::nanoseconds(0.1), neighbours, {}, {});
  ASSERT_EQ(objects.size(), 2u);
  const double aged = 0.5 * 2.0 * 0.01;
  EXPECT_NEAR(objects[0].clearance, 2 * kRadius + aged, 1e-12);
  EXPECT_NEAR(objects[1].clearance, 2 * kRadius + 0.3 + aged, 1e-12);
}

TEST(BrakingBarriers, ASafeStateHasANonNegativeBarrier) {
  // 1 m apart, closing at 1 m/s, braking together at 3 m/s^2: 1/6 m needed of 0.6 m.
  const BarrierGeometry g{Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0),
                          Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), 0.4};
  EXPECT_GT(relative_barrier_value(g, 3.0), 0);
  const BarrierGeometry late{Eigen::Vector3d::Zero(), Eigen::Vector3d(3, 0, 0),
                             Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), 0.4};
  EXPECT_LT(relative_barrier_value(late, 3.0), 0);
}

}  // namespace
}  // namespace lf::control
