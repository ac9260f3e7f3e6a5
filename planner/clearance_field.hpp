// Validity of agent positions and straight motions against the workspace and static obstacles.
// A precomputed distance grid answers most checks in nanoseconds; exact distances settle the rest.
#pragma once

#include <optional>
#include <vector>

#include "planner/instance.hpp"
#include "world/obstacle_distance.hpp"

namespace lf::planner {

using world::distance_to;
using world::ObstacleDistance;

class ClearanceField {
 public:
  // `sight_range`: the longest line of sight that callers test through open_within(); the grid
  // keeps distances up to it, so that open space is recognised without exact checks.
  explicit ClearanceField(const Instance& instance, double sight_range = 0);

  double agent_radius() const { return radius_; }
  bool planar() const { return planar_; }
  // The agent's sphere at p lies inside the workspace (x, y only when planar, where z is fixed).
  bool inside_workspace(const Vec3& p) const;
  // The nearest point whose sphere lies inside the workspace (a projection, so never farther
  // from any valid point than p was).
  Vec3 clamp_to_workspace(const Vec3& p) const {
    Vec3 q = p.cwiseMax(lower_).cwiseMin(upper_);
    if (planar_) q.z() = origin_.z();
    return q;
  }
  // The grid node of largest stored clearance in the box [lo, hi] and inside the workspace, or
  // nullopt when the box holds none. Passable gaps are wider than 2r >= 4 grid steps, so a gap
  // through the box always shows up here, and climbing the clearance from it finds the middle.
  std::optional<Vec3> clearest_node_in(const Vec3& lo, const Vec3& hi) const;
  // Unit direction in which the clearance grows fastest at p (zero inside an obstacle).
  Vec3 clearance_gradient(const Vec3& p) const;
  // Exact distance from p to the nearest obstacle, capped above the largest needed clearance.
  double exact_clearance(const Vec3& p) const { return exact_(p); }
  // The same, but saturating at `enough`: cheaper where only "at least enough?" matters.
  double exact_clearance(const Vec3& p, double enough) const { return exact_(p, enough); }
  // Lower bound of the clearance at p from the grid alone.
  double clearance_lower_bound(const Vec3& p) const;
  // True when every segment from p of length at most `range` trivially keeps the (slightly
  // reduced) clearance of link_valid(): no obstacle lies within range + r of p.
  bool open_within(const Vec3& p, double range) const {
    return clearance_lower_bound(p) >= range + radius_;
  }
  bool position_valid(const Vec3& p) const {
    return inside_workspace(p) && exact_clearance(p) >= radius_;
  }
  // Valid with the endpoint margin to spare: where an agent may stop or a roadmap vertex sit.
  bool position_roomy(const Vec3& p) const { return inside_workspace(p) && clears_with_margin(p); }
  // The sphere swept from a to b keeps clearance >= r (a is assumed valid; b is checked fully).
  // Conservative only where the segment grazes an obstacle to within 1e-4 m. Unless b is a fixed
  // target (a goal), b must also clear by a small margin: from a point at exactly r almost every
  // motion grazes, so such points would trap an agent.
  bool motion_valid(const Vec3& a, const Vec3& b, bool fixed_target = false) const {
    return inside_workspace(b) && (fixed_target || clears_with_margin(b)) &&
           segment_clear(a, b, radius_, 0);
  }
  // The sphere of radius r + extra swept from a to b clears the obstacles (and a, b are inside
  // the workspace): for curves that stray from the segment by at most `extra`.
  bool segment_clear_by(const Vec3& a, const Vec3& b, double extra) const {
    return inside_workspace(a) && inside_workspace(b) && segment_clear(a, b, radius_ + extra, 0);
  }
  double endpoint_margin() const { return endpoint_margin_; }
  // A roadmap link or line of sight: clear by the endpoint margin all along, as an agent must be
  // wherever it stops; a gap the roadmap threads is then one that agents can pass in steps.
  bool link_valid(const Vec3& a, const Vec3& b) const {
    return inside_workspace(b) && segment_clear(a, b, radius_ + endpoint_margin_, 0);
  }

 private:
  bool segment_clear(const Vec3& a, const Vec3& b, double radius, int depth) const;
  bool clears_with_margin(const Vec3& p) const {
    const double needed = radius_ + endpoint_margin_;
    return clearance_lower_bound(p) >= needed || exact_clearance(p) >= needed;
  }
  template <class Visit>
  void for_each_node_near(const ObstacleDistance::Bounds& bounds, double reach,
                          Visit&& visit) const;
  template <class Distance>
  void fill_near(const ObstacleDistance::Bounds& bounds, double reach, Distance&& distance);
  void store_lower_bound(std::size_t node, double distance);
  void fill_from_map_leaves();
  std::size_t node_index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(iz) * ny_ + iy) * nx_ + ix;
  }

  double radius_;
  double endpoint_margin_;
  bool planar_;
  Vec3 lower_;  // workspace shrunk by the agent radius
  Vec3 upper_;
  Vec3 origin_;
  double spacing_;
  double field_cap_;  // stored distances saturate here
  int nx_, ny_, nz_;
  ObstacleDistance exact_;
  std::vector<float> lower_bounds_;  // at grid nodes: the exact distance, rounded down
};

}  // namespace lf::planner
