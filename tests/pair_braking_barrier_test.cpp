// The braking-motion barriers against brute force: the least distance of two robots braking to
// rest, sampled finely; its derivatives by finite differences; and the property the filter rests
// on, that braking keeps every robot's share and the shares add up to dh/dt >= -gain h.
#include "control_agents/pair_braking_barrier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace lf::control {
namespace {

// Where a body is s seconds from now: on at its acceleration for its lag, then braking along its
// velocity then.
Eigen::Vector3d braked_position(const BrakingBody& body, double s) {
  const double coast = std::min(s, body.lag);
  Eigen::Vector3d p =
      body.position + body.velocity * coast + 0.5 * body.acceleration * coast * coast;
  const Eigen::Vector3d velocity = body.velocity + body.acceleration * body.lag;
  const double speed = velocity.norm();
  if (speed == 0 || s <= body.lag) return p;
  const double braked = std::min(s - body.lag, speed / body.braking);
  return p + velocity.normalized() * (speed * braked - 0.5 * body.braking * braked * braked);
}

double sampled_margin(const BrakingBody& a, const BrakingBody& b, double clearance) {
  double best = 1e9;
  for (double s = 0.01; s < 1.6; s += 1e-4)
    best = std::min(best, (braked_position(a, s) - braked_position(b, s)).norm());
  return best - clearance;
}

struct RandomPair {
  BrakingBody a, b;
};

RandomPair random_pair(std::mt19937& random) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto vector = [&] { return Eigen::Vector3d(unit(random), unit(random), unit(random)); };
  return {{vector(), vector() * 1.2, 3.5, 0.05 * (1 + unit(random)), vector() * 3},
          {vector() + Eigen::Vector3d(1, 0, 0), vector() * 1.2, 1.8, 0.1, vector() * 2}};
}

// The lagged dynamics over a small step: the acceleration moves towards the command.
BrakingBody stepped(BrakingBody body, const Eigen::Vector3d& command, double step) {
  body.position += body.velocity * step;
  body.velocity += body.acceleration * step;
  if (body.lag > 0)
    body.acceleration += (command - body.acceleration) * (step / body.lag);
  else
    body.velocity += (command - body.acceleration) * step;  // the command is the acceleration
  return body;
}

TEST(PairBraking, MarginIsTheLeastDistanceOfTheBrakingMotions) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 40; ++trial) {
    const RandomPair pair = random_pair(random);
    const double exact = pair_braking(pair.a, pair.b, 0.4).margin;
    const double sampled = sampled_margin(pair.a, pair.b, 0.4);
    EXPECT_LE(exact, sampled + 1e-4) << "trial " << trial;
    EXPECT_GE(exact, sampled - 1e-4) << "trial " << trial;
  }
}

TEST(PairBraking, DerivativesMatchFiniteDifferences) {
  std::mt19937 random(5);
  constexpr double kDelta = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const RandomPair pair = random_pair(random);
    const PairBraking exact = pair_braking(pair.a, pair.b, 0.4);
    for (int axis = 0; axis < 3; ++axis) {
      BrakingBody up = pair.a, down = pair.a;
      up.velocity[axis] += kDelta;
      down.velocity[axis] -= kDelta;
      const double own =
          (pair_braking(up, pair.b, 0.4).margin - pair_braking(down, pair.b, 0.4).margin) /
          (2 * kDelta);
      EXPECT_NEAR(own, exact.by_own_velocity[axis], 1e-5) << "trial " << trial;
      BrakingBody other_up = pair.b, other_down = pair.b;
      other_up.velocity[axis] += kDelta;
      other_down.velocity[axis] -= kDelta;
      const double other = (pair_braking(pair.a, other_up, 0.4).margin -
                            pair_braking(pair.a, other_down, 0.4).margin) /
                           (2 * kDelta);
      EXPECT_NEAR(other, exact.by_other_velocity[axis], 1e-5) << "trial " << trial;
    }
    // The drift: the margin's rate along the lagged dynamics with both commands at 0.
    const BrakingBody moved_a = stepped(pair.a, Eigen::Vector3d::Zero(), kDelta);
    const BrakingBody moved_b = stepped(pair.b, Eigen::Vector3d::Zero(), kDelta);
    const double drift = (pair_braking(moved_a, moved_b, 0.4).margin - exact.margin) / kDelta;
    EXPECT_NEAR(drift, exact.drift, 1e-4) << "trial " << trial;
    // What a command buys: the rate's change per unit of command.
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d unit_command = Eigen::Vector3d::Unit(axis);
      const double own = (pair_braking(stepped(pair.a, unit_command, kDelta), moved_b, 0.4).margin -
                          exact.margin) /
                             kDelta -
                         drift;
      EXPECT_NEAR(own, exact.by_own_command[axis], 1e-4) << "trial " << trial;
      const double other =
          (pair_braking(moved_a, stepped(pair.b, unit_command, kDelta), 0.4).margin -
           exact.margin) /
              kDelta -
          drift;
      EXPECT_NEAR(other, exact.by_other_command[axis], 1e-4) << "trial " << trial;
    }
  }
}

bool keeps(const HalfSpace& constraint, const Eigen::Vector3d& acceleration) {
  return constraint.normal.dot(acceleration) <= constraint.offset + 1e-9;
}

// Braking along the velocity the body has when its braking bites, after its lag.
Eigen::Vector3d braking(const BrakingBody& body) {
  const Eigen::Vector3d velocity = body.velocity + body.acceleration * body.lag;
  return velocity.norm() > 0 ? Eigen::Vector3d(-body.braking * velocity.normalized())
                             : Eigen::Vector3d::Zero();
}

// With both braking, each keeps its share; and any two accelerations that keep their shares
// keep dh/dt >= -gain h, the margin's rate measured by a small step of the pair's motion.
TEST(PairBraking, BrakingKeepsTheSharesAndTheSharesAddUp) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  const PairBarrierOptions options{0.4, 0.5, 50, false};
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    RandomPair pair = random_pair(random);
    if (trial % 2 == 0) {  // without a lag, the command is the acceleration
      pair.a.lag = pair.b.lag = 0;
      pair.a.acceleration = pair.b.acceleration = Eigen::Vector3d::Zero();
    }
    const PairBraking now = pair_braking(pair.a, pair.b, options.clearance);
    if (now.margin < 0) continue;
    const HalfSpace mine = pair_braking_barrier(pair.a, pair.b, options);
    const HalfSpace theirs = pair_braking_barrier(pair.b, pair.a, options);
    EXPECT_TRUE(keeps(mine, braking(pair.a))) << "trial " << trial;
    EXPECT_TRUE(keeps(theirs, braking(pair.b))) << "trial " << trial;
    // Random accelerations, kept only if they keep both shares.
    const Eigen::Vector3d a_acc(3 * unit(random), 3 * unit(random), 3 * unit(random));
    const Eigen::Vector3d b_acc(3 * unit(random), 3 * unit(random), 3 * unit(random));
    if (!keeps(mine, a_acc) || !keeps(theirs, b_acc)) continue;
    constexpr double kStep = 1e-6;
    const BrakingBody a = stepped(pair.a, a_acc, kStep), b = stepped(pair.b, b_acc, kStep);
    const double rate = (pair_braking(a, b, options.clearance).margin - now.margin) / kStep;
    EXPECT_GE(rate, -options.gain * now.margin - 1e-3) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(SurfaceBraking, MarginIsWhereBrakingStopsAlongTheNormal) {
  // 1 m from a wall at x = 0 and coming at it at 1 m/s: lag 0.1 s, then 1/(2*2) m of braking.
  const BrakingBody robot{{1, 0, 0}, {-1, 0.5, 0}, 2, 0.1};
  const PairBraking wall = surface_braking(robot, {0, 0, 0}, 0.2);
  const double speed = std::hypot(1.0, 0.5);
  const double along = 0.1 + speed / (2 * 2);  // coasting, then braking, in time x speed
  EXPECT_NEAR(wall.margin, 1 - along * 1 - 0.2, 1e-9);
  // Leaving it: the nearest is (nearly) now.
  const BrakingBody leaving{{1, 0, 0}, {1, 0, 0}, 2, 0.1};
  EXPECT_NEAR(surface_braking(leaving, {0, 0, 0}, 0.2).margin, 0.8 + 0.01, 1e-9);
}

// A robot slow but accelerating hard towards a wall gains speed through its lag before it can
// brake: its margin counts that, and the barrier forbids going on, though coasting at its
// velocity would leave room.
TEST(SurfaceBraking, AccelerationThroughTheLagCounts) {
  const BrakingBody coasting{{0.26, 0, 0}, {-0.15, 0, 0}, 3.5, 0.1};
  BrakingBody accelerating = coasting;
  accelerating.acceleration = {-3.7, 0, 0};
  const PairBarrierOptions options{0.2, 1, 50, false};
  EXPECT_GT(surface_braking(coasting, {0, 0, 0}, 0.2).margin, 0.02);
  EXPECT_LT(surface_braking(accelerating, {0, 0, 0}, 0.2).margin, 0);
  const HalfSpace held = surface_braking_barrier(accelerating, {0, 0, 0}, options);
  EXPECT_FALSE(keeps(held, accelerating.acceleration));
  EXPECT_TRUE(keeps(held, braking(accelerating)));
}

// A surface's margin is the least distance along its normal of the braking motion, sampled.
TEST(SurfaceBraking, MarginIsTheLeastOfTheBrakingMotionAlongTheNormal) {
  std::mt19937 random(23);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const BrakingBody robot{Eigen::Vector3d(1 + unit(random), unit(random), 0),
                            Eigen::Vector3d(unit(random), unit(random), 0), 3.5, 0.1,
                            Eigen::Vector3d(3 * unit(random), 3 * unit(random), 0)};
    const Eigen::Vector3d normal = robot.position.normalized();  // the plane through 0
    double sampled = 1e9;
    for (double s = 0.01; s < 1.6; s += 1e-4)
      sampled = std::min(sampled, normal.dot(braked_position(robot, s)));
    EXPECT_NEAR(surface_braking(robot, {0, 0, 0}, 0.2).margin, sampled - 0.2, 1e-4)
        << "trial " << trial;
  }
}

// A box's margin is the braking motion's least exterior distance to it, sampled finely.
TEST(BoxBraking, MarginIsTheLeastDistanceOfTheBrakingMotionToTheBox) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.6, 1.5, 0.5));
  for (int trial = 0; trial < 60; ++trial) {
    const BrakingBody robot{Eigen::Vector3d(0.3 + 1.2 * unit(random), 0.75 + 1.5 * unit(random),
                                            0.25 + 0.6 * unit(random)),
                            Eigen::Vector3d(unit(random), unit(random), 0.3 * unit(random)), 1.8,
                            0.1, Eigen::Vector3d(2 * unit(random), 2 * unit(random), 0)};
    if (box.contains(robot.position)) continue;
    double sampled = 1e9;
    for (double s = 0.01; s < 1.6; s += 1e-4)
      sampled = std::min(sampled, box.exteriorDistance(braked_position(robot, s)));
    const double exact = box_braking(robot, box, 0.2).margin;
    EXPECT_NEAR(exact, sampled - 0.2, 1e-4) << "trial " << trial;
  }
}

// Past a box's corner and turning away from it, the plane of its nearest face would say the
// braking motion goes through it; the box says it stays clear.
TEST(BoxBraking, ARobotLeavingPastACornerIsNotHeldByTheFacesPlane) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(2.7, 1.0, 0), Eigen::Vector3d(3.3, 2.5, 0.5));
  const BrakingBody robot{{3.4, 2.75, 0.25}, {1, -0.6, 0}, 1.8, 0.1};
  const Eigen::Vector3d corner(3.3, 2.5, 0.25);
  EXPECT_LT(surface_braking(robot, corner, 0.2).margin, 0);
  EXPECT_GT(box_braking(robot, box, 0.2).margin, 0.05);
}

}  // namespace
}  // namespace lf::control
