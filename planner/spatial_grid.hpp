// Buckets points (agents' positions) into cubic cells over the workspace for neighbour queries.
// Counting sort into a flat array: O(n + cells) to build, no hashing, no allocation once sized.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

class SpatialGrid {
 public:
  // Points within `cell_size` of each other always fall in the same or adjacent cells.
  SpatialGrid(const Workspace& workspace, double cell_size);

  // Indexes points[i] for every i with include(i); the rest are left out.
  template <class Include>
  void build(const std::vector<Vec3>& points, Include&& include);
  void build(const std::vector<Vec3>& points) {
    build(points, [](std::size_t) { return true; });
  }

  // Calls visit(i) for every indexed point in p's cell and the cells around it.
  template <class Visit>
  void for_each_near(const Vec3& p, Visit&& visit) const;

 private:
  std::uint32_t cell_of(const Vec3& p) const;

  Vec3 origin_;
  double cell_size_;
  std::array<int, 3> cells_{};
  std::vector<std::uint32_t> cell_start_;  // CSR offsets, one past the last cell
  std::vector<std::uint32_t> members_;
  std::vector<std::uint32_t> point_cell_;
};

template <class Include>
void SpatialGrid::build(const std::vector<Vec3>& points, Include&& include) {
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  point_cell_.resize(points.size());
  std::size_t count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!include(i)) continue;
    point_cell_[i] = cell_of(points[i]);
    ++cell_start_[point_cell_[i] + 1];
    ++count;
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  members_.resize(count);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (include(i)) members_[fill[point_cell_[i]]++] = static_cast<std::uint32_t>(i);
  }
}

template <class Visit>
void SpatialGrid::for_each_near(const Vec3& p, Visit&& visit) const {
  const std::uint32_t cell = cell_of(p);
  const int cx = static_cast<int>(cell % cells_[0]);
  const int cy = static_cast<int>(cell / cells_[0] % cells_[1]);
  const int cz = static_cast<int>(cell / cells_[0] / cells_[1]);
  for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, cells_[2] - 1); ++z) {
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, cells_[1] - 1); ++y) {
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cells_[0] - 1); ++x) {
        const std::size_t c = (static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x;
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) visit(members_[k]);
      }
    }
  }
}

}  // namespace lf::planner
