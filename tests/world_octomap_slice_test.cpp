// A map's horizontal slice (world/octomap_slice.hpp) against brute force over every leaf: pruned
// leaves larger than the resolution, a window smaller than the map, heights outside it, the cap.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

#include "world/octomap_slice.hpp"

namespace lf::world {
namespace {

// A 0.8 m cube filled (pruned into leaves of 0.2, 0.4 m and more) and scattered single voxels.
octomap::OcTree test_map() {
  octomap::OcTree tree(0.1);
  for (double x = 0.05; x < 0.8; x += 0.1)
    for (double y = 0.05; y < 0.8; y += 0.1)
      for (double z = 0.05; z < 0.8; z += 0.1)
        tree.updateNode(octomap::point3d(x + 1.6, y + 1.6, z), true);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(0, 39);
  for (int i = 0; i < 400; ++i)
    tree.updateNode(octomap::point3d(0.1f * cell(rng) + 0.05f, 0.1f * cell(rng) + 0.05f,
                                     0.1f * (cell(rng) % 20) + 0.05f),
                    i % 5 != 0);  // a fifth free: they must be left out
  tree.updateInnerOccupancy();
  tree.prune();
  return tree;
}

using CellKey = std::tuple<long, long, long>;  // centre x, y and size, in millimetres

CellKey key_of(double x, double y, double size) {
  return {std::lround(x * 1000), std::lround(y * 1000), std::lround(size * 1000)};
}

std::set<CellKey> brute_force(const octomap::OcTree& tree, double z, const Eigen::Vector2d& min,
                              const Eigen::Vector2d& max) {
  std::set<CellKey> cells;
  for (auto leaf = tree.begin_leafs(), end = tree.end_leafs(); leaf != end; ++leaf) {
    if (!tree.isNodeOccupied(*leaf)) continue;
    const double half = leaf.getSize() / 2;
    if (z < leaf.getZ() - half || z >= leaf.getZ() + half) continue;
    if (leaf.getX() + half <= min.x() || leaf.getX() - half >= max.x()) continue;
    if (leaf.getY() + half <= min.y() || leaf.getY() - half >= max.y()) continue;
    cells.insert(key_of(leaf.getX(), leaf.getY(), leaf.getSize()));
  }
  return cells;
}

std::set<CellKey> keys(const MapSlice& slice) {
  std::set<CellKey> cells;
  for (const SliceCell& cell : slice.cells)
    cells.insert(key_of(cell.center.x(), cell.center.y(), cell.size));
  return cells;
}

TEST(OctomapSlice, EqualsBruteForceAtEveryHeightAndWindow) {
  const octomap::OcTree tree = test_map();
  bool saw_pruned = false;
  // Heights inside voxels and on their faces (the leaf above is cut).
  for (double z = 0.0; z < 2.1; z += 0.05) {
    for (const auto& [min, max] :
         {std::pair{Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4)},
          std::pair{Eigen::Vector2d(1.02, 0.53), Eigen::Vector2d(2.07, 3.31)},
          std::pair{Eigen::Vector2d(-5, -5), Eigen::Vector2d(50, 50)}}) {
      const MapSlice slice = occupied_slice(tree, z, min, max, 100000);
      EXPECT_FALSE(slice.truncated);
      EXPECT_EQ(keys(slice), brute_force(tree, z, min, max)) << "z " << z;
      EXPECT_EQ(keys(slice).size(), slice.cells.size()) << "a cell twice at z " << z;
      for (const SliceCell& cell : slice.cells) saw_pruned |= cell.size > 0.15;
    }
  }
  EXPECT_TRUE(saw_pruned) << "the test map has no pruned leaf";
}

TEST(OctomapSlice, HeightsOutsideTheMapCutNothingAndTheCapTruncates) {
  const octomap::OcTree tree = test_map();
  EXPECT_TRUE(occupied_slice(tree, 5.0, {0, 0}, {4, 4}, 1000).cells.empty());
  EXPECT_TRUE(occupied_slice(tree, -1.0, {0, 0}, {4, 4}, 1000).cells.empty());
  EXPECT_TRUE(occupied_slice(tree, 0.35, {3, 3}, {1, 1}, 1000).cells.empty());  // empty window
  const MapSlice full = occupied_slice(tree, 0.35, {0, 0}, {4, 4}, 1000);
  ASSERT_GT(full.cells.size(), 5u);
  const MapSlice capped = occupied_slice(tree, 0.35, {0, 0}, {4, 4}, 5);
  EXPECT_TRUE(capped.truncated);
  EXPECT_EQ(capped.cells.size(), 5u);
  EXPECT_FALSE(occupied_slice(tree, 0.35, {0, 0}, {4, 4}, full.cells.size()).truncated);
  EXPECT_TRUE(occupied_slice(octomap::OcTree(0.1), 0.5, {0, 0}, {4, 4}, 10).cells.empty());
}

}  // namespace
}  // namespace lf::world
