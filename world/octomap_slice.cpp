#include "world/octomap_slice.hpp"

#include <octomap/OcTree.h>

#include <algorithm>

namespace lf::world {

MapSlice occupied_slice(const octomap::OcTree& tree, double z, const Eigen::Vector2d& min,
                        const Eigen::Vector2d& max, std::size_t max_cells) {
  MapSlice slice;
  // The bounding-box iterator walks keys, so the box is clamped to the tree's known extent: a
  // window beyond the map's key range would wrap around.
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  if (tree.size() == 0 || z < z0 || z > z1) return slice;
  // Half a voxel either side: on a face, the key of z may round to the voxel below.
  const double margin = tree.getResolution() / 2;
  const octomap::point3d low(static_cast<float>(std::max(min.x(), x0)),
                             static_cast<float>(std::max(min.y(), y0)),
                             static_cast<float>(std::max(z - margin, z0)));
  const octomap::point3d high(static_cast<float>(std::min(max.x(), x1)),
                              static_cast<float>(std::min(max.y(), y1)),
                              static_cast<float>(std::min(z + margin, z1)));
  if (low.x() > high.x() || low.y() > high.y()) return slice;
  for (auto leaf = tree.begin_leafs_bbx(low, high), end = tree.end_leafs_bbx(); leaf != end;
       ++leaf) {
    if (!tree.isNodeOccupied(*leaf)) continue;
    // The iterator also gives leaves that only touch the box (its key ranges are inclusive).
    const double half = leaf.getSize() / 2;
    if (!(z >= leaf.getZ() - half && z < leaf.getZ() + half)) continue;
    if (leaf.getX() + half <= min.x() || leaf.getX() - half >= max.x()) continue;
    if (leaf.getY() + half <= min.y() || leaf.getY() - half >= max.y()) continue;
    if (slice.cells.size() == max_cells) {
      slice.truncated = true;
      break;
    }
    slice.cells.push_back({{leaf.getX(), leaf.getY()}, leaf.getSize()});
  }
  return slice;
}

}  // namespace lf::world
