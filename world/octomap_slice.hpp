// A horizontal slice of an OctoMap: the occupied leaves that a plane at height z cuts, within an
// x-y window, each as the square it covers. What the web view draws as the map at a chosen height.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace octomap {
class OcTree;
}

namespace lf::world {

struct SliceCell {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double size = 0;  // metres: the leaf's edge (pruned leaves are larger than the resolution)
};

struct MapSlice {
  std::vector<SliceCell> cells;
  bool truncated = false;  // more cells were cut than `max_cells`: the first ones are kept
};

// The occupied leaves whose cube holds height z (bottom face included, top face not: a plane on a
// face cuts the leaf above) and overlaps the window [min, max] in x-y.
MapSlice occupied_slice(const octomap::OcTree& tree, double z, const Eigen::Vector2d& min,
                        const Eigen::Vector2d& max, std::size_t max_cells);

}  // namespace lf::world
