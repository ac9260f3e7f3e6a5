// The braking-motion barriers against brute force: the least distance of two robots braking to
// rest, sampled finely; its derivatives by finite differences; and the property the filter rests
// on, that braking keeps every robot's share and the shares add up to dh/dt >= -gain h.
#include "control_agents/pair_braking_barrier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace lf::control {
namespace {

// Where a body is s seconds from now: on at its velocity for its lag, then braking along it.
Eigen::Vector3d braked_position(const BrakingBody& body, double s) {
  const double coast = std::min(s, body.lag);
  Eigen::Vector3d p = body.position + body.velocity * coast;
  const double speed = body.velocity.norm();
  if (speed == 0 || s <= body.lag) return p;
  const double braked = std::min(s - body.lag, speed / body.braking);
  return p + body.velocity.normalized() * (speed * braked - 0.5 * body.braking * braked * braked);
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
  return {{vector(), vector() * 1.2, 3.5, 0.05 * (1 + unit(random))},
          {vector() + Eigen::Vector3d(1, 0, 0), vector() * 1.2, 1.8, 0.1}};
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
    BrakingBody moved_a = pair.a, moved_b = pair.b;
    moved_a.position += pair.a.velocity * kDelta;
    moved_b.position += pair.b.velocity * kDelta;
    const double drift = (pair_braking(moved_a, moved_b, 0.4).margin - exact.margin) / kDelta;
    EXPECT_NEAR(drift, exact.drift, 1e-4) << "trial " << trial;
  }
}

bool keeps(const HalfSpace& constraint, const Eigen::Vector3d& acceleration) {
  return constraint.normal.dot(acceleration) <= constraint.offset + 1e-9;
}

Eigen::Vector3d braking(const BrakingBody& body) {
  return body.velocity.norm() > 0 ? Eigen::Vector3d(-body.braking * body.velocity.normalized())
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
    pair.a.lag = pair.b.lag = 0;  // the rate of a lagged motion is not the model's own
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
    BrakingBody a = pair.a, b = pair.b;
    a.position += a.velocity * kStep;
    a.velocity += a_acc * kStep;
    b.position += b.velocity * kStep;
    b.velocity += b_acc * kStep;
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

// A box's margin is the braking motion's least exterior distance to it, sampled finely.
TEST(BoxBraking, MarginIsTheLeastDistanceOfTheBrakingMotionToTheBox) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.6, 1.5, 0.5));
  for (int trial = 0; trial < 60; ++trial) {
    const BrakingBody robot{Eigen::Vector3d(0.3 + 1.2 * unit(random), 0.75 + 1.5 * unit(random),
                                            0.25 + 0.6 * unit(random)),
                            Eigen::Vector3d(unit(random), unit(random), 0.3 * unit(random)), 1.8,
                            0.1};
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
