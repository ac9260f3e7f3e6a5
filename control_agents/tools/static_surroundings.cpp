#include "control_agents/tools/static_surroundings.hpp"

#include <algorithm>

namespace lf::control {
namespace {

// Points whose directions from the robot are closer than this (cos 30 degrees) share a cone: the
// nearer one stands for both.
constexpr double kSameConeCosine = 0.866;

}  // namespace

StaticSurroundings::StaticSurroundings(const planner::Instance& instance, double range)
    : workspace_(instance.workspace),
      planar_(instance.workspace.planar()),
      range_(range),
      distance_(instance, range) {}

void StaticSurroundings::near(const Eigen::Vector3d& p, bool with_floor,
                              std::vector<Eigen::Vector3d>& out) {
  out.clear();
  candidates_.clear();
  distance_.nearest_points_within(p, range_, candidates_);
  std::sort(candidates_.begin(), candidates_.end(),
            [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
              return (a - p).squaredNorm() < (b - p).squaredNorm();
            });
  for (const Eigen::Vector3d& q : candidates_) {
    if (out.size() == kMaxPoints) break;
    const Eigen::Vector3d direction = (q - p).normalized();
    const bool shares_cone = std::any_of(out.begin(), out.end(), [&](const Eigen::Vector3d& kept) {
      return (kept - p).normalized().dot(direction) > kSameConeCosine;
    });
    // A point at the robot's centre has no direction: keep it (the filter pushes the robot out).
    if (!shares_cone || (q - p).squaredNorm() == 0) out.push_back(q);
  }
  const int axes = planar_ ? 2 : 3;
  for (int axis = 0; axis < axes; ++axis) {
    if (p[axis] - workspace_.min[axis] < range_ && (axis < 2 || with_floor)) {
      Eigen::Vector3d wall = p;
      wall[axis] = workspace_.min[axis];
      out.push_back(wall);
    }
    if (workspace_.max[axis] - p[axis] < range_) {
      Eigen::Vector3d wall = p;
      wall[axis] = workspace_.max[axis];
      out.push_back(wall);
    }
  }
}

}  // namespace lf::control
