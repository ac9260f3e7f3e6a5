// One agent's cost-to-go phi over the roadmap, by Dijkstra from its goal, evaluated lazily: only
// vertices the search asks about are settled (as LaCAM3's dist_table does on grids).
// Also the obstacle-aware descent direction of LF's gradient formula, and phi at any point.
#pragma once

#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "planner/clearance_field.hpp"
#include "planner/roadmap.hpp"

namespace lf::planner {

class CostToGo {
 public:
  static constexpr float kUnreachable = std::numeric_limits<float>::infinity();

  CostToGo(const Roadmap& roadmap, const ClearanceField& field, const Vec3& goal);

  const Vec3& goal() const { return goal_; }
  // phi(v): the roadmap distance from v to the goal; kUnreachable if none.
  float at(std::uint32_t vertex);
  // Radius of the neighbourhood N(p, V) used for gradients and point estimates.
  double neighbourhood_radius() const { return radius_; }
  // True when some vertex in sight of p leads to the goal (or the goal itself is in sight).
  bool reachable_from(const Vec3& p, const ClearanceField& field);

 private:
  struct Entry {
    float cost;
    std::uint32_t vertex;
    bool operator>(const Entry& other) const { return cost > other.cost; }
  };

  const Roadmap& roadmap_;
  Vec3 goal_;
  double radius_;
  bool anchored_ = false;
  std::vector<float> cost_;
  std::vector<char> settled_;  // char, not bool: this is the hot loop
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier_;
};

}  // namespace lf::planner
