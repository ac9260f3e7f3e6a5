// The bodies of a mixed fleet: the exact swept and piece checks against dense sampling in time.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "world/robot_body.hpp"

namespace lf::world {
namespace {

RobotBody flyer(double radius) {
  return {RobotKind::multirotor, radius, 0};
}
RobotBody rover(double radius, double height) {
  return {RobotKind::ground, radius, height};
}

TEST(RobotBody, KindsReadAndSpellTheSame) {
  for (RobotKind kind : {RobotKind::multirotor, RobotKind::ground})
    EXPECT_EQ(robot_kind_named(to_string(kind)), kind);
  EXPECT_FALSE(robot_kind_named("boat").has_value());
}

TEST(RobotBody, AMultirotorClearsAGroundRobotAboveItsHeightPlusItsRadius) {
  const RobotBody small = flyer(0.1), rover_body = rover(0.3, 0.5);
  const Vec3 ground_at(0, 0, 0.25);
  EXPECT_TRUE(bodies_apart(small, Vec3(0, 0, 0.6), rover_body, ground_at));
  EXPECT_FALSE(bodies_apart(small, Vec3(0, 0, 0.59), rover_body, ground_at));
  EXPECT_TRUE(bodies_apart(small, Vec3(0.4, 0, 0.3), rover_body, ground_at));  // beside it
  EXPECT_FALSE(bodies_apart(small, Vec3(0.39, 0, 0.3), rover_body, ground_at));
  EXPECT_TRUE(bodies_apart(rover_body, ground_at, small, Vec3(0, 0, 0.6)));  // either order
  // Two ground robots keep apart in the plane, whatever their z.
  EXPECT_FALSE(bodies_apart(rover(0.2, 0.4), Vec3(0, 0, 0), rover(0.2, 0.4), Vec3(0.3, 0, 1)));
  // Two multirotors keep the sum of their radii.
  EXPECT_TRUE(bodies_apart(flyer(0.3), Vec3(0, 0, 1), flyer(0.1), Vec3(0.4, 0, 1)));
  EXPECT_FALSE(bodies_apart(flyer(0.3), Vec3(0, 0, 1), flyer(0.1), Vec3(0.39, 0, 1)));
}

TEST(RobotBody, AGroundRobotMeetsWhatReachesIntoItsHeightAsUprightPrisms) {
  const std::vector<Obstacle> obstacles{
      SphereObstacle{Vec3(1, 1, 0.8), 0.5},        // reaches down to 0.3: a disc of 0.4 at z 0.5
      SphereObstacle{Vec3(2, 2, 1.2), 0.5},        // bottom at 0.7: above the robot
      CylinderObstacle{Vec2(3, 3), 0.2, 0.45, 2},  // a lamp hanging to 0.45
      BoxObstacle{Vec3(4, 4, 0.6), Vec3(5, 5, 0.7)}};  // above
  const auto footprints = ground_footprints(obstacles, 0, 0.5);
  ASSERT_EQ(footprints.size(), 2u);
  const auto& disc = std::get<CylinderObstacle>(footprints[0]);
  EXPECT_NEAR(disc.radius, 0.4, 1e-12);
  EXPECT_EQ(disc.z_min, 0);
  EXPECT_EQ(disc.z_max, 0.5);
  const auto& lamp = std::get<CylinderObstacle>(footprints[1]);
  EXPECT_EQ(lamp.center, Vec2(3, 3));
  EXPECT_EQ(lamp.z_min, 0);
}

Vec3 random_point(std::mt19937_64& rng, double z_lo, double z_hi) {
  std::uniform_real_distribution<double> xy(-1, 1), z(z_lo, z_hi);
  return {xy(rng), xy(rng), z(rng)};
}

RobotBody random_body(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> radius(0.05, 0.4), height(0.1, 0.8);
  return std::uniform_int_distribution<int>(0, 1)(rng) ? rover(radius(rng), height(rng))
                                                       : flyer(radius(rng));
}

// Straight moves: the exact check agrees with 4000 samples in time (a margin of 2 mm either way
// keeps sampling's misses of a graze out of the comparison).
TEST(RobotBody, SweptCheckAgreesWithSampling) {
  std::mt19937_64 rng(7);
  int disagreements = 0, collisions = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const RobotBody a = random_body(rng), b = random_body(rng);
    const auto z_of = [&](const RobotBody& body) {
      return body.kind == RobotKind::ground ? std::pair{0.1, 0.1} : std::pair{0.0, 1.5};
    };
    const Vec3 a0 = random_point(rng, z_of(a).first, z_of(a).second);
    const Vec3 a1 = random_point(rng, z_of(a).first, z_of(a).second);
    const Vec3 b0 = random_point(rng, z_of(b).first, z_of(b).second);
    const Vec3 b1 = random_point(rng, z_of(b).first, z_of(b).second);
    const auto sampled = [&](double margin) {
      for (int k = 0; k <= 4000; ++k) {
        const double alpha = k / 4000.0;
        if (!bodies_apart(a, a0 + alpha * (a1 - a0), b, b0 + alpha * (b1 - b0), margin))
          return false;
      }
      return true;
    };
    const bool exact = bodies_swept_apart(a, a0, a1, b, b0, b1);
    collisions += !exact;
    if (exact && !sampled(-2e-3)) ++disagreements;  // exact says apart, samples touch
    if (!exact && sampled(2e-3)) ++disagreements;   // exact says touch, samples keep apart
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(collisions, 400);  // the trials test both answers
}

// The gap over straight moves is the least of the gaps at 4000 instants (to their spacing), and
// bodies_apart holds exactly for margins up to the gap at an instant.
TEST(RobotBody, SweptGapIsTheLeastGapAlongTheMoves) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    const RobotBody a = random_body(rng), b = random_body(rng);
    const Vec3 a0 = random_point(rng, 0, 1.5), a1 = random_point(rng, 0, 1.5);
    const Vec3 b0 = random_point(rng, 0, 1.5), b1 = random_point(rng, 0, 1.5);
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 4000; ++k) {
      const double alpha = k / 4000.0;
      sampled = std::min(sampled, body_gap(a, a0 + alpha * (a1 - a0), b, b0 + alpha * (b1 - b0)));
    }
    const double swept = swept_body_gap(a, a0, a1, b, b0, b1);
    EXPECT_LE(swept, sampled + 1e-9);
    EXPECT_GE(swept, sampled - 2e-3);
    const double at_start = body_gap(a, a0, b, b0);
    EXPECT_TRUE(bodies_apart(a, a0, b, b0, at_start - 1e-9));
    EXPECT_FALSE(bodies_apart(a, a0, b, b0, at_start + 1e-9));
  }
}

// Flown pieces: never apart where sampling touches (exact or conservative), and exact for pairs
// of one kind.
TEST(RobotBody, PieceCheckIsNeverOptimistic) {
  std::mt19937_64 rng(11);
  int optimistic = 0, pessimistic_same_kind = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const RobotBody a = random_body(rng), b = random_body(rng);
    const auto point = [&](const RobotBody& body) {
      return body.kind == RobotKind::ground ? random_point(rng, 0.1, 0.1)
                                            : random_point(rng, 0.0, 1.5);
    };
    const ReferencePiece pa{point(a), point(a), point(a)}, pb{point(b), point(b), point(b)};
    const auto sampled = [&](double margin) {
      for (int k = 0; k <= 4000; ++k) {
        const double u = k / 4000.0;
        if (!bodies_apart(a, pa.position(u), b, pb.position(u), margin)) return false;
      }
      return true;
    };
    const bool apart = bodies_pieces_apart(a, pa, b, pb);
    if (apart && !sampled(-2e-3)) ++optimistic;
    if (!apart && a.kind == b.kind && sampled(2e-3)) ++pessimistic_same_kind;
  }
  EXPECT_EQ(optimistic, 0);
  EXPECT_EQ(pessimistic_same_kind, 0);
}

}  // namespace
}  // namespace lf::world
