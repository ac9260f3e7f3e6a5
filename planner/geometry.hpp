// Closed-form distances between points, segments and synchronously moving spheres.
// The swept check is the last constraint of LF's problem definition, evaluated exactly.
#pragma once

#include <algorithm>

#include "planner/instance.hpp"

namespace lf::planner {

// Minimum over alpha in [0, 1] of the distance between two agents that move linearly and
// synchronously from a0 to a1 and from b0 to b1. Their offset is linear in alpha, so the minimum
// of the quadratic is at the clamped vertex.
inline double swept_squared_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                     const Vec3& b1) {
  const Vec3 offset = a0 - b0;
  const Vec3 drift = (a1 - a0) - (b1 - b0);
  const double drift2 = drift.squaredNorm();
  double alpha = 0;
  if (drift2 > 0) alpha = std::clamp(-offset.dot(drift) / drift2, 0.0, 1.0);
  return (offset + alpha * drift).squaredNorm();
}

inline double point_segment_squared_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = 0;
  if (len2 > 0) t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

}  // namespace lf::planner
