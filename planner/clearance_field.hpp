// Validity of agent positions and straight motions against the workspace and static obstacles.
// A precomputed distance grid answers most checks in nanoseconds; exact distances settle the rest.
#pragma once

#include <vector>

#include "planner/instance.hpp"
#include "planner/obstacle_distance.hpp"

namespace lf::planner {

class ClearanceField {
 public:
  explicit ClearanceField(const Instance& instance);

  double agent_radius() const { return radius_; }
  bool planar() const { return planar_; }
  // The agent's sphere at p lies inside the workspace (x, y only when planar, where z is fixed).
  bool inside_workspace(const Vec3& p) const;
  // Exact distance from p to the nearest obstacle, capped above the largest needed clearance.
  double exact_clearance(const Vec3& p) const { return exact_(p); }
  // Lower bound of the clearance at p from the grid alone.
  double clearance_lower_bound(const Vec3& p) const;
  bool position_valid(const Vec3& p) const {
    return inside_workspace(p) && exact_clearance(p) >= radius_;
  }
  // The sphere swept from a to b keeps clearance >= r (a is assumed valid; b is checked fully).
  // Conservative only where the segment grazes an obstacle to within 1e-4 m.
  bool motion_valid(const Vec3& a, const Vec3& b) const {
    return inside_workspace(b) && segment_clear(a, b, 0);
  }

 private:
  bool segment_clear(const Vec3& a, const Vec3& b, int depth) const;
  void fill_near(const ObstacleDistance::Bounds& bounds, const Instance& instance,
                 std::size_t obstacle);
  std::size_t node_index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(iz) * ny_ + iy) * nx_ + ix;
  }

  double radius_;
  bool planar_;
  Vec3 lower_;  // workspace shrunk by the agent radius
  Vec3 upper_;
  Vec3 origin_;
  double spacing_;
  int nx_, ny_, nz_;
  ObstacleDistance exact_;
  std::vector<float> lower_bounds_;  // at grid nodes: the exact distance, rounded down
};

}  // namespace lf::planner
