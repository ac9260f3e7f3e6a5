#include "control_agents/halfspace_projection.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace lf::control {
namespace {

// A unit normal whose component outside the span of the active normals is at most this long
// counts as dependent on them: the null-space direction of two unit normals at angle theta carries
// rounding of about eps / theta, so a threshold above sqrt(eps) cannot mistake a dependent normal
// for an independent one.
constexpr double kDependentLength = 1e-7;

// n . x - b carries rounding of a few eps (|n|_1 |x|_inf + |b|), so a constraint counts as
// violated only when it is off by more than 1e-12 of that scale (thousands of ulps, plus an
// absolute 1e-12 |n|_1), which keeps rounding from re-adding an active constraint or its copy.
constexpr double kViolationTolerance = 1e-12;

// Multiplier rates (dimensionless, unit normals) no larger than this are rounding of a zero, so
// they cannot block a step.
constexpr double kPositiveRate = 1e-12;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The same constraint with a unit normal: unit . x <= offset (normal assumed nonzero).
struct UnitHalfSpace {
  Eigen::Vector3d unit;
  double offset = 0;
};

UnitHalfSpace unit_half_space(const HalfSpace& h) {
  // Dividing by the largest entry first keeps the norm of tiny or huge normals from under/overflow.
  const double scale = h.normal.cwiseAbs().maxCoeff();
  const Eigen::Vector3d scaled = h.normal / scale;
  const double length = scaled.norm();
  return {scaled / length, h.offset / scale / length};
}

// The working set of the dual method: at most 3 independent unit normals (columns), the index of
// each in the input and its Lagrange multiplier (in unit-normal scale).
struct ActiveSet {
  Eigen::Matrix3d normals = Eigen::Matrix3d::Zero();
  Eigen::Vector3d multipliers = Eigen::Vector3d::Zero();
  std::array<std::size_t, 3> index{};
  int size = 0;

  bool contains(std::size_t i) const {
    return std::find(index.begin(), index.begin() + size, i) != index.begin() + size;
  }
  void add(std::size_t i, const Eigen::Vector3d& unit, double multiplier) {
    normals.col(size) = unit;
    multipliers(size) = multiplier;
    index[static_cast<std::size_t>(size)] = i;
    ++size;
  }
  void remove(int slot) {
    for (int j = slot; j + 1 < size; ++j) {
      normals.col(j) = normals.col(j + 1);
      multipliers(j) = multipliers(j + 1);
      index[static_cast<std::size_t>(j)] = index[static_cast<std::size_t>(j) + 1];
    }
    --size;
  }
};

// Adding a constraint with unit normal a moves the point along -z and the active multipliers at
// rate -r, where a = N r + z splits a into the span of the active normals N and its complement
// (Goldfarb-Idnani with H = I: z = (I - N (N^T N)^-1 N^T) a, r = (N^T N)^-1 N^T a).
struct StepDirection {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  // the first active.size entries are used
};

StepDirection step_direction(const ActiveSet& active, const Eigen::Vector3d& a) {
  StepDirection step;
  if (active.size == 0) {
    step.z = a;
  } else if (active.size == 1) {
    const Eigen::Vector3d n = active.normals.col(0);
    step.r(0) = n.dot(a);
    step.z = n.cross(a.cross(n));  // a - (n . a) n, orthogonal to n to relative precision
  } else if (active.size == 2) {
    const Eigen::Vector3d n0 = active.normals.col(0);
    const Eigen::Vector3d n1 = active.normals.col(1);
    const Eigen::Vector3d c = n0.cross(n1);           // spans the null space of N^T
    const double gram_determinant = c.squaredNorm();  // 1 - (n0 . n1)^2, without cancellation
    step.z = c * (c.dot(a) / gram_determinant);
    const double g = n0.dot(n1), d0 = n0.dot(a), d1 = n1.dot(a);
    step.r(0) = (d0 - g * d1) / gram_determinant;  // N^T N r = N^T a, solved by hand
    step.r(1) = (d1 - g * d0) / gram_determinant;
  } else {
    step.r = active.normals.partialPivLu().solve(a);  // three normals span R^3, so z = 0
  }
  return step;
}

// Finite entries, and no zero normal with a negative offset (0 <= offset < 0 holds nowhere).
bool inputs_admissible(const Eigen::Vector3d& target, std::span<const HalfSpace> constraints) {
  if (!target.allFinite()) return false;
  for (const HalfSpace& h : constraints) {
    if (!h.normal.allFinite() || !std::isfinite(h.offset)) return false;
    if (h.normal.isZero(0) && h.offset < 0) return false;
  }
  return true;
}

// The inactive constraint that x violates by the largest distance, or -1 when there is none.
std::ptrdiff_t most_violated(std::span<const HalfSpace> constraints, const Eigen::Vector3d& x,
                             const ActiveSet& active) {
  const double x_scale = 1 + x.cwiseAbs().maxCoeff();
  std::ptrdiff_t worst = -1;
  double worst_excess = 0, worst_length2 = 1;  // its distance: worst_excess / sqrt(worst_length2)
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const HalfSpace& h = constraints[i];
    const double excess = h.normal.dot(x) - h.offset;
    const double tolerance =
        kViolationTolerance * (std::abs(h.offset) + h.normal.lpNorm<1>() * x_scale);
    if (excess <= tolerance || active.contains(i)) continue;
    // Distances compared squared and cross-multiplied (no root or division); should that
    // overflow, the pick is merely not the largest, which the method does not rely on.
    const double length2 = h.normal.squaredNorm();
    if (worst < 0 || excess * excess * worst_length2 > worst_excess * worst_excess * length2) {
      worst = static_cast<std::ptrdiff_t>(i);
      worst_excess = excess;
      worst_length2 = length2;
    }
  }
  return worst;
}

// The active constraint whose multiplier reaches zero first along the step, and the step length
// at which it does (infinite and -1 when none decreases).
std::pair<int, double> blocking_constraint(const ActiveSet& active, const StepDirection& step) {
  int blocking = -1;
  double length = kInfinity;
  for (int j = 0; j < active.size; ++j) {
    if (step.r(j) <= kPositiveRate) continue;
    const double reach = active.multipliers(j) / step.r(j);
    if (reach < length) {
      blocking = j;
      length = reach;
    }
  }
  return {blocking, length};
}

// Makes the violated constraint p active, moving x and the multipliers along the dual steps of
// Goldfarb & Idnani: a full step reaches p's boundary; a partial one stops where an active
// multiplier reaches zero and drops that constraint, and then p is tried again. False when no
// point satisfies p together with the active constraints, or at the iteration limit.
bool add_constraint(const HalfSpace& h, std::size_t p, Eigen::Vector3d& x, ActiveSet& active,
                    int& iterations, int limit) {
  const UnitHalfSpace c = unit_half_space(h);
  double multiplier = 0;
  for (;;) {
    if (++iterations > limit) return false;
    const StepDirection step = step_direction(active, c.unit);
    const auto [blocking, dual_length] = blocking_constraint(active, step);
    const double zz = step.z.squaredNorm();
    const bool dependent = zz <= kDependentLength * kDependentLength;
    // p's normal in the span of the active ones with no multiplier to trade: the dual is unbounded.
    if (dependent && blocking < 0) return false;
    const double excess = std::max(c.unit.dot(x) - c.offset, 0.0);
    const double primal_length = dependent ? kInfinity : excess / zz;  // a . z = |z|^2
    const double t = std::min(primal_length, dual_length);
    if (!dependent) x -= t * step.z;
    for (int j = 0; j < active.size; ++j)
      active.multipliers(j) = std::max(active.multipliers(j) - t * step.r(j), 0.0);
    multiplier += t;
    if (primal_length <= dual_length) {
      active.add(p, c.unit, multiplier);
      return true;
    }
    active.remove(blocking);
  }
}

}  // namespace

int projection_iteration_limit(std::size_t constraint_count) {
  constexpr std::size_t kCap = (std::numeric_limits<int>::max() - 10) / 4;
  return static_cast<int>(4 * std::min(constraint_count, kCap) + 10);
}

Projection project_onto_halfspaces(const Eigen::Vector3d& target,
                                   std::span<const HalfSpace> constraints) {
  Projection result;
  if (!inputs_admissible(target, constraints)) return result;
  const int limit = projection_iteration_limit(constraints.size());
  // The unconstrained minimum with no active constraint is dual feasible; each added constraint
  // keeps it so, and the first primal feasible point is the optimum.
  Eigen::Vector3d x = target;
  ActiveSet active;
  for (std::ptrdiff_t p = most_violated(constraints, x, active); p >= 0;
       p = most_violated(constraints, x, active)) {
    const auto i = static_cast<std::size_t>(p);
    if (!add_constraint(constraints[i], i, x, active, result.iterations, limit)) return result;
  }
  if (!x.allFinite()) return result;  // an offset too far for a double along a tiny normal
  result.feasible = true;
  result.point = x;
  return result;
}

}  // namespace lf::control
