#include "planner/hnode.hpp"

#include <cmath>

namespace lf::planner {

ConfigKey make_config_key(const std::vector<Vec3>& config, double cell_size, int step) {
  ConfigKey key;
  key.cells.reserve(config.size() * 3 + 1);
  key.cells.push_back(step);
  std::size_t hash = 0xcbf29ce484222325ull ^ static_cast<std::uint32_t>(step);
  for (const Vec3& p : config) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto cell = static_cast<std::int32_t>(std::floor(p[axis] / cell_size));
      key.cells.push_back(cell);
      hash = (hash ^ static_cast<std::uint32_t>(cell)) * 0x100000001b3ull;
    }
  }
  key.hash = hash;
  return key;
}

}  // namespace lf::planner
