#include "server/fleet_plan.hpp"

#include <algorithm>
#include <cmath>

namespace lf::server {

using planner::Path;
using planner::Vec3;

bool covers(const FleetPlan& plan, const PlanningSnapshot& snapshot) {
  if (plan.paths.empty() || plan.robots.size() != snapshot.robots.size()) return false;
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i)
    if (plan.robots[i] != snapshot.robots[i].id) return false;
  return true;
}

std::size_t step_at(const FleetPlan& plan, TimeMs t) {
  const double elapsed_s = static_cast<double>(t - plan.t0_ms) / 1000.0;
  return static_cast<std::size_t>(std::max(0.0, std::floor(elapsed_s / plan.dt)));
}

Vec3 position_on(const Path& path, double step) {
  if (step <= 0) return path.front();
  const auto k = static_cast<std::size_t>(std::floor(step));
  if (k + 1 >= path.size()) return path.back();
  return path[k] + (step - static_cast<double>(k)) * (path[k + 1] - path[k]);
}

Path steps_between(const Path& path, std::size_t from, std::size_t until) {
  Path steps;
  for (std::size_t k = from; k <= until; ++k) steps.push_back(path[std::min(k, path.size() - 1)]);
  return steps;
}

Path suffix_from(const Path& path, std::size_t k) {
  if (k >= path.size()) return {path.back()};
  return Path(path.begin() + static_cast<std::ptrdiff_t>(k), path.end());
}

Vec3 velocity_into(const FleetPlan& plan, std::size_t robot, std::size_t k) {
  const Path& path = plan.paths[robot];
  const Vec3 start =
      robot < plan.start_velocities.size() ? plan.start_velocities[robot] : Vec3::Zero();
  if (k == 0 || path.size() < 2) return k == 0 ? start : Vec3::Zero();
  const std::size_t at = std::min(k, path.size() - 1);
  if (at < k) return Vec3::Zero();  // resting after the path's end
  return (path[at] - path[at - 1]) / plan.dt;
}

}  // namespace lf::server
