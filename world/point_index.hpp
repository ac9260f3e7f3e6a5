// A k-d tree over a fixed set of 3-D points (nanoflann), answering radius and nearest queries.
// Used for roadmap neighbourhoods N(p, V) in the gradient of LF's section "Coarse Roadmap".
#pragma once

#include <cstdint>
#include <memory>
#include <nanoflann.hpp>
#include <vector>

#include "world/shapes.hpp"

namespace lf::world {

class PointIndex {
 public:
  struct Match {
    std::uint32_t index;
    double squared_distance;
  };

  explicit PointIndex(std::vector<Vec3> points);
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  const std::vector<Vec3>& points() const { return cloud_.points; }
  // Clears `out`, then fills it with every point within `radius` of `query` (unsorted).
  void within(const Vec3& query, double radius, std::vector<Match>& out) const {
    out.clear();
    for_each_within(query, radius, [&](std::uint32_t i, double d2) { out.push_back({i, d2}); });
  }
  // Calls visit(index, squared_distance) for every point within `radius`, in no set order.
  template <class Visit>
  void for_each_within(const Vec3& query, double radius, Visit&& visit) const {
    if (cloud_.points.empty()) return;
    Visitor<Visit> visitor{radius * radius, visit};
    tree_->findNeighbors(visitor, query.data(), nanoflann::SearchParams(32, 0, false));
  }
  // Index of the nearest point; the set must not be empty.
  std::uint32_t nearest(const Vec3& query) const;

 private:
  struct Cloud {
    std::vector<Vec3> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                   Cloud, 3, std::uint32_t>;
  // nanoflann's result-set protocol, forwarding each hit instead of storing it.
  template <class Visit>
  struct Visitor {
    double radius2;
    Visit& visit;
    std::size_t size() const { return 0; }
    bool full() const { return true; }
    double worstDist() const { return radius2; }
    bool addPoint(double dist2, std::uint32_t index) {
      if (dist2 < radius2) visit(index, dist2);
      return true;
    }
  };
  Cloud cloud_;
  std::unique_ptr<Tree> tree_;  // refers to cloud_, so the index is neither copied nor moved
};

}  // namespace lf::world
