// The nearest acceptable point around a centre, searched ring by ring: how the planner finds a
// place near a goal when the goal itself will not do (refuges from people, hold points that give
// way to other goals). Rings are horizontal, so a planar workspace keeps its plane.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>

#include "planner/geometry.hpp"

namespace lf::planner {

struct RingSearch {
  double spacing = 0.1;  // m between rings, and the first ring's radius
  int rings = 20;
  int points_per_ring = 16;  // evenly spaced in the horizontal plane
};

// On the innermost ring around `centre` holding a point that `accept` takes, the accepted point
// nearest `towards`; none when no ring holds one. `accept` is called nearest-first only as far as
// needed: a point no nearer than the best so far on its ring is skipped.
template <class Accept>
std::optional<Vec3> nearest_on_rings(const Vec3& centre, const Vec3& towards,
                                     const RingSearch& search, Accept&& accept) {
  for (int ring = 1; ring <= search.rings; ++ring) {
    std::optional<Vec3> best;
    double best_distance = 0;
    for (int k = 0; k < search.points_per_ring; ++k) {
      const double angle = 2 * std::numbers::pi * k / search.points_per_ring;
      const Vec3 p = centre + ring * search.spacing * Vec3(std::cos(angle), std::sin(angle), 0);
      const double distance = (p - towards).norm();
      if (best && distance >= best_distance) continue;
      if (!accept(p)) continue;
      best = p;
      best_distance = distance;
    }
    if (best) return best;
  }
  return std::nullopt;
}

}  // namespace lf::planner
