#include "planner/spatial_grid.hpp"

#include <algorithm>
#include <cmath>

namespace lf::planner {

SpatialGrid::SpatialGrid(const Workspace& workspace, double cell_size)
    : origin_(workspace.min), cell_size_(cell_size) {
  const Vec3 extent = workspace.max - workspace.min;
  for (int axis = 0; axis < 3; ++axis) {
    cells_[axis] = std::max(1, static_cast<int>(std::floor(extent[axis] / cell_size)) + 1);
  }
  cell_start_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2] + 1, 0);
}

std::uint32_t SpatialGrid::cell_of(const Vec3& p) const {
  // Points outside the workspace join the border cells, which keeps queries correct for them too
  // (a clamped point is never farther from its true neighbours' cells than one cell).
  std::array<int, 3> c{};
  for (int axis = 0; axis < 3; ++axis) {
    const int raw = static_cast<int>(std::floor((p[axis] - origin_[axis]) / cell_size_));
    c[axis] = std::clamp(raw, 0, cells_[axis] - 1);
  }
  return static_cast<std::uint32_t>((c[2] * cells_[1] + c[1]) * cells_[0] + c[0]);
}

}  // namespace lf::planner
