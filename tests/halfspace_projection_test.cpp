// The projection onto an intersection of half-spaces (the CBF safety filter's QP): closed-form
// cases, an octagon, bad inputs, and thousands of random and degenerate problems checked against a
// brute-force oracle that tries every active set of at most 3 independent constraints.
#include "control_agents/halfspace_projection.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace lf::control {
namespace {

using Eigen::Vector3d;
using Constraints = std::vector<HalfSpace>;

// Distance by which x violates h (negative inside).
double violation(const HalfSpace& h, const Vector3d& x) {
  return (h.normal.dot(x) - h.offset) / h.normal.norm();
}

bool satisfies_all(const Constraints& constraints, const Vector3d& x, double tolerance) {
  for (const HalfSpace& h : constraints)
    if (violation(h, x) > tolerance) return false;
  return true;
}

// The projection, by enumeration: the optimum's active set contains at most 3 independent
// constraints, and projecting target onto the affine intersection of their boundaries gives it;
// so the nearest candidate that satisfies every constraint is the optimum, and no such candidate
// (the empty set's candidate being target itself) means the intersection is empty.
Projection brute_force_projection(const Vector3d& target, const Constraints& constraints) {
  Projection best;
  double best_distance = std::numeric_limits<double>::infinity();
  const auto consider = [&](const std::vector<int>& subset) {
    const auto k = static_cast<Eigen::Index>(subset.size());
    Vector3d x = target;
    if (k > 0) {
      Eigen::MatrixXd n(3, k);
      Eigen::VectorXd b(k);
      for (Eigen::Index j = 0; j < k; ++j) {
        const HalfSpace& h = constraints[static_cast<std::size_t>(subset[j])];
        n.col(j) = h.normal / h.normal.norm();
        b(j) = h.offset / h.normal.norm();
      }
      if (Eigen::JacobiSVD<Eigen::MatrixXd>(n).singularValues()(k - 1) < 1e-6) return;
      // KKT of min |x - target|^2 s.t. N^T x = b: x = target - d, d the least-norm solution of
      // N^T d = N^T target - b (orthogonal factors, not the normal equations, for accuracy).
      const Eigen::MatrixXd nt = n.transpose();
      x = target -
          Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(nt).solve(nt * target - b);
    }
    const double distance = (x - target).norm();
    if (distance < best_distance && satisfies_all(constraints, x, 1e-9)) {
      best_distance = distance;
      best.feasible = true;
      best.point = x;
    }
  };
  const int m = static_cast<int>(constraints.size());
  consider({});
  for (int i = 0; i < m; ++i) {
    consider({i});
    for (int j = i + 1; j < m; ++j) {
      consider({i, j});
      for (int k = j + 1; k < m; ++k) consider({i, j, k});
    }
  }
  return best;
}

// The problem in full precision, for a failure message.
std::string describe(const Vector3d& target, const Constraints& constraints) {
  std::ostringstream out;
  out.precision(17);
  out << "target " << target.transpose() << "\n";
  for (const HalfSpace& h : constraints)
    out << "  " << h.normal.transpose() << " | " << h.offset << "\n";
  return out.str();
}

struct OracleTally {
  int cases = 0;
  int feasible = 0;
};

// Solves the problem both ways and compares: the same feasibility, the same point to 1e-7, a
// point that satisfies every constraint, z = 0 kept for planar problems, within the step limit.
void expect_matches_oracle(const Vector3d& target, const Constraints& constraints,
                           OracleTally& tally, bool planar) {
  const Projection expected = brute_force_projection(target, constraints);
  const Projection got = project_onto_halfspaces(target, constraints);
  ++tally.cases;
  if (expected.feasible) ++tally.feasible;
  EXPECT_LE(got.iterations, projection_iteration_limit(constraints.size()));
  ASSERT_EQ(got.feasible, expected.feasible) << describe(target, constraints);
  if (!expected.feasible) return;
  EXPECT_LT((got.point - expected.point).norm(), 1e-7)
      << "got " << got.point.transpose() << ", oracle " << expected.point.transpose() << "\n"
      << describe(target, constraints);
  EXPECT_TRUE(satisfies_all(constraints, got.point, 1e-9));
  if (planar) {
    EXPECT_EQ(got.point.z(), 0.0);
  }
}

class RandomProblems {
 public:
  explicit RandomProblems(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(rng_); }
  double gaussian() { return std::normal_distribution<>()(rng_); }

  // A random direction scaled by 10^[-2, 2], in the xy plane when planar.
  Vector3d normal(bool planar) {
    Vector3d n;
    do {
      n = Vector3d(gaussian(), gaussian(), planar ? 0.0 : gaussian());
    } while (n.norm() < 1e-3);
    return n * std::pow(10.0, uniform(-2, 2));
  }
  Vector3d point(bool planar, double spread) {
    return spread * Vector3d(gaussian(), gaussian(), planar ? 0.0 : gaussian());
  }
  // The half-space with this normal whose boundary is at signed distance d beyond p.
  static HalfSpace through(const Vector3d& n, const Vector3d& p, double d) {
    return {n, n.dot(p) + d * n.norm()};
  }

 private:
  std::mt19937 rng_;
};

TEST(HalfspaceProjection, NoConstraintsGiveTheTarget) {
  const Vector3d target(1.5, -2, 0.25);
  const Projection p = project_onto_halfspaces(target, {});
  ASSERT_TRUE(p.feasible);
  EXPECT_EQ(p.point, target);
  EXPECT_EQ(p.iterations, 0);
}

TEST(HalfspaceProjection, FeasibleTargetIsKept) {
  const Vector3d target(0.5, 0.5, 0.5);
  const Constraints box = {{Vector3d::UnitX(), 1},  {-Vector3d::UnitX(), 0},
                           {Vector3d::UnitY(), 1},  {-Vector3d::UnitY(), 0},
                           {Vector3d::UnitZ(), 1},  {-Vector3d::UnitZ(), 0},
                           {Vector3d(1, 1, 1), 1.5}};  // through the target
  const Projection p = project_onto_halfspaces(target, box);
  ASSERT_TRUE(p.feasible);
  EXPECT_EQ(p.point, target);
  EXPECT_EQ(p.iterations, 0);
}

TEST(HalfspaceProjection, SingleHalfSpaceIsTheAnalyticProjection) {
  const Vector3d n(3, -4, 12);  // length 13
  const double b = 2;
  const Vector3d target(5, 1, 4);  // n . target = 59
  const Projection p = project_onto_halfspaces(target, Constraints{{n, b}});
  ASSERT_TRUE(p.feasible);
  const Vector3d expected = target - (59.0 - b) / 169.0 * n;
  EXPECT_LT((p.point - expected).norm(), 1e-14);
  EXPECT_NEAR(n.dot(p.point), b, 1e-12);
  EXPECT_EQ(p.iterations, 1);
}

TEST(HalfspaceProjection, TinyViolationsAreProjected) {
  // Only rounding-level excess (1e-12 of the size of the terms) is tolerated, not 1e-10 of it.
  const Vector3d n = Vector3d(1, 2, -2) / 3;
  for (const double relative : {1e-6, 1e-9, 1e-10}) {
    for (const double offset : {0.0, 1.0, 100.0}) {
      const Vector3d target = (offset + relative * (1 + offset)) * n + Vector3d(2, -2, -1) / 3;
      const Projection p = project_onto_halfspaces(target, Constraints{{n, offset}});
      ASSERT_TRUE(p.feasible);
      EXPECT_NEAR(n.dot(p.point), offset, 1e-14 * (1 + offset)) << relative << " " << offset;
    }
  }
}

TEST(HalfspaceProjection, OppositeHalfSpacesWithAGapAreInfeasible) {
  const Vector3d n(0.3, -1, 2);
  // n . x <= -1 and n . x >= 1 (with the second normal at another length).
  const Constraints gap = {{n, -1}, {-2.5 * n, -2.5}};
  for (const Vector3d& target : {Vector3d(0, 0, 0), Vector3d(4, 1, -3), Vector3d(-1, 2, 0.5)}) {
    const Projection p = project_onto_halfspaces(target, gap);
    EXPECT_FALSE(p.feasible) << target.transpose();
    EXPECT_LE(p.iterations, projection_iteration_limit(gap.size()));
  }
  // A touching pair (n . x = 1 exactly) is feasible: the plane itself.
  const Constraints plane = {{n, 1}, {-n, -1}};
  const Projection touching = project_onto_halfspaces(Vector3d(1, 1, 1), plane);
  ASSERT_TRUE(touching.feasible);
  EXPECT_NEAR(n.dot(touching.point), 1, 1e-12);
}

// The regular octagon of circumradius 2 in the xy plane: faces at angles (k + 1/2) 45 degrees.
Constraints octagon() {
  Constraints faces;
  const double apothem = 2 * std::cos(std::numbers::pi / 8);
  for (int k = 0; k < 8; ++k) {
    const double angle = (k + 0.5) * std::numbers::pi / 4;
    faces.push_back({Vector3d(std::cos(angle), std::sin(angle), 0), apothem});
  }
  return faces;
}

// Nearest point of the octagon's boundary to an outside point, over its 8 edges.
Vector3d nearest_on_octagon(const Vector3d& target) {
  Vector3d best = Vector3d::Zero();
  for (int k = 0; k < 8; ++k) {
    const double a0 = k * std::numbers::pi / 4, a1 = (k + 1) * std::numbers::pi / 4;
    const Vector3d v0(2 * std::cos(a0), 2 * std::sin(a0), 0),
        v1(2 * std::cos(a1), 2 * std::sin(a1), 0);
    const double s = std::clamp((target - v0).dot(v1 - v0) / (v1 - v0).squaredNorm(), 0.0, 1.0);
    const Vector3d q = v0 + s * (v1 - v0);
    if (k == 0 || (q - target).norm() < (best - target).norm()) best = q;
  }
  return best;
}

TEST(HalfspaceProjection, OctagonGivesItsNearestPoint) {
  const Constraints faces = octagon();
  // Straight out from a face's middle, and straight out from a vertex.
  const double apothem = 2 * std::cos(std::numbers::pi / 8);
  const double face = 0.5 * std::numbers::pi / 4;
  const Projection to_face =
      project_onto_halfspaces(Vector3d(5 * std::cos(face), 5 * std::sin(face), 0), faces);
  ASSERT_TRUE(to_face.feasible);
  EXPECT_LT((to_face.point - apothem * Vector3d(std::cos(face), std::sin(face), 0)).norm(), 1e-12);
  const Projection to_vertex = project_onto_halfspaces(Vector3d(0, 7, 0), faces);
  ASSERT_TRUE(to_vertex.feasible);
  EXPECT_LT((to_vertex.point - Vector3d(0, 2, 0)).norm(), 1e-12);
  // All round.
  for (int i = 0; i < 72; ++i) {
    const double angle = i * std::numbers::pi / 36 + 0.01;
    const double radius = 2.5 + (i % 5);
    const Vector3d target(radius * std::cos(angle), radius * std::sin(angle), 0);
    const Projection p = project_onto_halfspaces(target, faces);
    ASSERT_TRUE(p.feasible);
    EXPECT_LT((p.point - nearest_on_octagon(target)).norm(), 1e-12) << target.transpose();
    EXPECT_EQ(p.point.z(), 0.0);
  }
}

TEST(HalfspaceProjection, ZeroAndNonFiniteInputs) {
  const Vector3d target(1, 2, 3);
  const HalfSpace plane{Vector3d::UnitX(), 0};
  // A zero normal: 0 <= offset holds everywhere or nowhere.
  const Projection ignored = project_onto_halfspaces(
      target, Constraints{{Vector3d::Zero(), 0}, plane, {Vector3d::Zero(), 1}});
  ASSERT_TRUE(ignored.feasible);
  EXPECT_EQ(ignored.point, Vector3d(0, 2, 3));
  EXPECT_FALSE(
      project_onto_halfspaces(target, Constraints{plane, {Vector3d::Zero(), -1e-300}}).feasible);
  // Anything non-finite.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(project_onto_halfspaces(Vector3d(nan, 0, 0), Constraints{plane}).feasible);
  EXPECT_FALSE(project_onto_halfspaces(Vector3d(0, inf, 0), {}).feasible);
  EXPECT_FALSE(project_onto_halfspaces(target, Constraints{{Vector3d(1, nan, 0), 0}}).feasible);
  EXPECT_FALSE(project_onto_halfspaces(target, Constraints{{Vector3d(inf, 0, 0), 0}}).feasible);
  EXPECT_FALSE(
      project_onto_halfspaces(target, Constraints{plane, {Vector3d::UnitY(), nan}}).feasible);
  EXPECT_FALSE(project_onto_halfspaces(target, Constraints{{Vector3d::UnitY(), inf}}).feasible);
}

TEST(HalfspaceProjection, NormalsOfAnyLengthGiveTheSamePoint) {
  const Vector3d target(2, 2, 0.5);  // all three active at (1, 1, 0), multipliers 1/2
  const Constraints unit = {{Vector3d::UnitX(), 1}, {Vector3d::UnitY(), 1}, {Vector3d(1, 1, 1), 2}};
  const Projection reference = project_onto_halfspaces(target, unit);
  ASSERT_TRUE(reference.feasible);
  EXPECT_LT((reference.point - Vector3d(1, 1, 0)).norm(), 1e-12);
  for (const double scale : {1e-200, 1e-8, 3.0, 1e12, 1e200}) {
    Constraints scaled = unit;
    for (HalfSpace& h : scaled) {
      h.normal *= scale;
      h.offset *= scale;
    }
    const Projection p = project_onto_halfspaces(target, scaled);
    ASSERT_TRUE(p.feasible) << scale;
    EXPECT_LT((p.point - reference.point).norm(), 1e-12) << scale;
  }
}

// General random problems, feasible or not: random normals and offsets around the origin.
TEST(HalfspaceProjection, RandomProblemsMatchTheOracle) {
  OracleTally tally;
  for (unsigned seed = 0; seed < 3000; ++seed) {
    RandomProblems random(seed);
    const bool planar = seed % 3 == 0;
    const int m = random.integer(1, 12);
    Constraints constraints;
    for (int i = 0; i < m; ++i)
      constraints.push_back(RandomProblems::through(random.normal(planar), Vector3d::Zero(),
                                                    random.uniform(-1.5, 1.5)));
    const Vector3d target = random.point(planar, 3);
    SCOPED_TRACE(testing::Message() << "seed " << seed << ", m " << m);
    expect_matches_oracle(target, constraints, tally, planar);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.feasible, tally.cases / 4);
  EXPECT_LT(tally.feasible, tally.cases * 3 / 4);
}

// Problems built around an interior point (so feasible), target well outside.
TEST(HalfspaceProjection, FeasibleRandomProblemsMatchTheOracle) {
  OracleTally tally;
  for (unsigned seed = 0; seed < 2000; ++seed) {
    RandomProblems random(100000 + seed);
    const bool planar = seed % 2 == 0;
    const int m = random.integer(1, 12);
    const Vector3d inside = random.point(planar, 1);
    Constraints constraints;
    for (int i = 0; i < m; ++i)
      constraints.push_back(
          RandomProblems::through(random.normal(planar), inside, random.uniform(0, 1.5)));
    const Vector3d target = inside + random.point(planar, 4);
    SCOPED_TRACE(testing::Message() << "seed " << seed << ", m " << m);
    expect_matches_oracle(target, constraints, tally, planar);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.feasible, tally.cases);
}

// One degenerate addition to a problem built round the anchor point.
void add_degeneracy(RandomProblems& random, bool planar, const Vector3d& anchor,
                    const Vector3d& target, Constraints& constraints) {
  const auto pick = [&]() -> const HalfSpace& {
    return constraints[static_cast<std::size_t>(
        random.integer(0, static_cast<int>(constraints.size()) - 1))];
  };
  const double gap = random.integer(0, 2) == 0 ? random.uniform(-0.5, 0.5) : 0.0;
  const int kind = random.integer(0, 7);
  switch (kind) {
    case 0:  // an exact duplicate
      constraints.push_back(pick());
      break;
    case 1: {  // the same half-space with a longer or shorter normal
      const HalfSpace h = pick();
      const double s = random.uniform(0.1, 10);
      constraints.push_back({s * h.normal, s * h.offset});
      break;
    }
    case 2: {  // parallel, shifted
      const HalfSpace h = pick();
      constraints.push_back({h.normal, h.offset + random.uniform(-1, 1) * h.normal.norm()});
      break;
    }
    case 3: {  // opposite: the pair pinches to a plane (gap 0), a slab, or nothing
      const Vector3d n = random.normal(planar);
      constraints.push_back(RandomProblems::through(n, anchor, 0));
      constraints.push_back(RandomProblems::through(-random.uniform(0.1, 10) * n, anchor, gap));
      break;
    }
    case 4:  // two opposite pairs: a line through the anchor (a point in the plane), or nothing
    case 5:  // three: the anchor alone, or nothing
      for (int pair = 0, pairs = kind == 4 || planar ? 2 : 3; pair < pairs; ++pair) {
        const Vector3d n = random.normal(planar);
        constraints.push_back(RandomProblems::through(n, anchor, 0));
        constraints.push_back(RandomProblems::through(-n, anchor, pair == 0 ? gap : 0.0));
      }
      break;
    case 6:  // through the target
      constraints.push_back(RandomProblems::through(random.normal(planar), target, 0));
      break;
    default:  // redundant: far out beyond the anchor
      for (int i = random.integer(1, 4); i > 0; --i)
        constraints.push_back(
            RandomProblems::through(random.normal(planar), anchor, random.uniform(3, 20)));
  }
}

TEST(HalfspaceProjection, DegenerateProblemsMatchTheOracle) {
  OracleTally tally;
  for (unsigned seed = 0; seed < 4000; ++seed) {
    RandomProblems random(200000 + seed);
    const bool planar = seed % 2 == 1;
    const Vector3d anchor = random.point(planar, 1);
    const Vector3d target = anchor + random.point(planar, 3);
    Constraints constraints;
    for (int i = random.integer(1, 4); i > 0; --i)
      constraints.push_back(
          RandomProblems::through(random.normal(planar), anchor, random.uniform(-0.3, 1)));
    for (int i = random.integer(1, 4); i > 0 && constraints.size() < 7; --i)
      add_degeneracy(random, planar, anchor, target, constraints);
    if (constraints.size() > 12) constraints.resize(12);
    SCOPED_TRACE(testing::Message() << "seed " << seed << ", m " << constraints.size());
    expect_matches_oracle(target, constraints, tally, planar);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.feasible, tally.cases / 4);
  EXPECT_LT(tally.feasible, tally.cases);
}

// The sizes a safety filter meets (up to 64 constraints), most of them inactive.
TEST(HalfspaceProjection, ManyConstraintsMatchTheOracle) {
  OracleTally tally;
  for (unsigned seed = 0; seed < 40; ++seed) {
    RandomProblems random(300000 + seed);
    const bool planar = seed % 2 == 0;
    const int m = random.integer(24, 64);
    const Vector3d inside = random.point(planar, 1);
    Constraints constraints;
    for (int i = 0; i < m; ++i)
      constraints.push_back(
          RandomProblems::through(random.normal(planar), inside, random.uniform(0.2, 3)));
    const Vector3d target = inside + random.point(planar, 3);
    SCOPED_TRACE(testing::Message() << "seed " << seed << ", m " << m);
    expect_matches_oracle(target, constraints, tally, planar);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.feasible, tally.cases);
}

}  // namespace
}  // namespace lf::control
