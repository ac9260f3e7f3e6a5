// Closed-form distances between points, segments and synchronously moving spheres.
// The swept check is the last constraint of LF's problem definition, evaluated exactly.
#pragma once

#include <algorithm>

#include "planner/instance.hpp"
#include "world/swept_distance.hpp"

namespace lf::planner {

// The closest approach of two agents moving linearly and synchronously (world/, shared with the
// simulator's ground truth).
using world::swept_squared_distance;

// Whether two points moving linearly and synchronously (a0 -> a1, b0 -> b1, alpha in [0, 1]) stay
// at least `reach` apart, where the reach itself changes linearly from reach0 to reach1 (a
// predicted radius that grows with uncertainty, or a cut that recovers). Exact: the squared gap
// |offset(alpha)|^2 - reach(alpha)^2 is a quadratic in alpha. A negative reach counts as 0 (its
// chord lies above max(reach, 0), so this errs on the safe side).
inline bool swept_clear_of_changing_reach(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                          const Vec3& b1, double reach0, double reach1) {
  reach0 = std::max(reach0, 0.0);
  reach1 = std::max(reach1, 0.0);
  const Vec3 offset = a0 - b0;
  const Vec3 drift = (a1 - a0) - (b1 - b0);
  const double growth = reach1 - reach0;
  const double a = drift.squaredNorm() - growth * growth;
  const double half_b = offset.dot(drift) - reach0 * growth;
  const double c = offset.squaredNorm() - reach0 * reach0;
  if (c < 0 || a + 2 * half_b + c < 0) return false;                            // at alpha = 0 or 1
  if (a > 0 && half_b < 0 && -half_b < a) return c - half_b * half_b / a >= 0;  // the vertex
  return true;
}

inline double point_segment_squared_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = 0;
  if (len2 > 0) t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

}  // namespace lf::planner
