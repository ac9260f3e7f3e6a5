// The closest approach of two points moving linearly and synchronously: the swept check of LF's
// problem definition (the planner's, planner/geometry.hpp), and the simulator's ground truth for
// robots moving in jumps (sim_fleet/collision_monitor.hpp, observe_moves).
#pragma once

#include <algorithm>

#include "world/shapes.hpp"

namespace lf::world {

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

}  // namespace lf::world
