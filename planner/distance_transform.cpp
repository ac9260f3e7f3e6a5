#include "planner/distance_transform.hpp"

#include <algorithm>
#include <limits>

namespace lf::planner {

namespace {

// The lower envelope of the parabolas (q - p)^2 + f(p), sampled at q = 0..n-1.
void transform_line(const std::vector<float>& f, int n, std::vector<float>& out,
                    std::vector<int>& apex, std::vector<float>& boundary) {
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInfinity) continue;
    float s = -kInfinity;
    while (k >= 0) {
      const int p = apex[k];
      s = ((f[q] + float(q) * q) - (f[p] + float(p) * p)) / (2.0f * (q - p));
      if (s > boundary[k]) break;
      --k;
    }
    ++k;
    apex[k] = q;
    boundary[k] = k == 0 ? -kInfinity : s;
    boundary[k + 1] = kInfinity;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) out[q] = kInfinity;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (boundary[j + 1] < q) ++j;
    const float offset = float(q - apex[j]);
    out[q] = offset * offset + f[apex[j]];
  }
}

}  // namespace

void squared_distance_transform(std::vector<float>& grid, const std::array<int, 3>& size) {
  const std::array<std::size_t, 3> stride{1, static_cast<std::size_t>(size[0]),
                                          static_cast<std::size_t>(size[0]) * size[1]};
  int longest = std::max({size[0], size[1], size[2]});
  std::vector<float> line(longest), out(longest), boundary(longest + 1);
  std::vector<int> apex(longest);
  for (int axis = 0; axis < 3; ++axis) {
    const int n = size[axis];
    if (n <= 1) continue;
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int j = 0; j < size[b]; ++j) {
      for (int i = 0; i < size[a]; ++i) {
        const std::size_t base = i * stride[a] + j * stride[b];
        for (int q = 0; q < n; ++q) line[q] = grid[base + q * stride[axis]];
        transform_line(line, n, out, apex, boundary);
        for (int q = 0; q < n; ++q) grid[base + q * stride[axis]] = out[q];
      }
    }
  }
}

}  // namespace lf::planner
