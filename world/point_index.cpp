#include "world/point_index.hpp"

namespace lf::world {

PointIndex::PointIndex(std::vector<Vec3> points) : cloud_{std::move(points)} {
  tree_ = std::make_unique<Tree>(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
}

std::uint32_t PointIndex::nearest(const Vec3& query) const {
  std::uint32_t index = 0;
  double dist2 = 0;
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&index, &dist2);
  tree_->findNeighbors(result, query.data(), nanoflann::SearchParams());
  return index;
}

}  // namespace lf::world
