// Exact squared Euclidean distance transform of a 3-D grid, separably in linear time.
// Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled Functions", ToC 2012.
#pragma once

#include <array>
#include <vector>

namespace lf::planner {

// In place: cells holding 0 are sources, cells holding +infinity are not; afterwards each cell
// holds its squared distance, in cells, to the nearest source. Layout: x fastest, then y, then z.
void squared_distance_transform(std::vector<float>& grid, const std::array<int, 3>& size);

}  // namespace lf::planner
