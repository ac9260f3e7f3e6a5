#include "control_agents/tools/static_surroundings.hpp"

#include <algorithm>

namespace lf::control {
namespace {

// Points whose directions from the robot are closer than this (cos 30 degrees) share a cone: the
// nearer one stands for both.
constexpr double kSameConeCosine = 0.866;

}  // namespace

StaticSurroundings::StaticSurroundings(const world::Workspace& workspace,
                                       const std::vector<world::Obstacle>& obstacles,
                                       const octomap::OcTree* map, double range)
    : workspace_(workspace),
      planar_(workspace.planar()),
      range_(range),
      distance_(workspace, obstacles, map, range) {}

void StaticSurroundings::near(const Eigen::Vector3d& p, double radius, bool with_floor,
                              std::vector<SafetyObject>& out) {
  using Nearby = world::ObstacleDistance::Nearby;
  out.clear();
  const auto add = [&](const Nearby& solid) {
    // A centre or axis is kept at its radius more, and the robot may slide round it.
    SafetyObject object{SafetyObjectKind::surface, solid.point, Eigen::Vector3d::Zero(),
                        radius + solid.radius,     0,           solid.radius == 0};
    if (solid.box) object.box = Eigen::AlignedBox3d(solid.box->min, solid.box->max);
    object.upright_axis = solid.upright_axis;
    out.push_back(object);
  };
  candidates_.clear();
  distance_.solids_within(p, range_, candidates_);
  const auto gap = [&](const Nearby& s) { return (s.point - p).norm() - s.radius; };
  std::sort(candidates_.begin(), candidates_.end(),
            [&](const Nearby& a, const Nearby& b) { return gap(a) < gap(b); });
  for (const Nearby& solid : candidates_) {
    if (out.size() == kMaxPoints) break;
    const Eigen::Vector3d direction = (solid.point - p).normalized();
    const bool shares_cone = std::any_of(out.begin(), out.end(), [&](const SafetyObject& kept) {
      return (kept.point - p).normalized().dot(direction) > kSameConeCosine;
    });
    // A point at the robot's centre has no direction: keep it (the filter pushes the robot out).
    if (!shares_cone || (solid.point - p).squaredNorm() == 0) add(solid);
  }
  const int axes = planar_ ? 2 : 3;
  for (int axis = 0; axis < axes; ++axis) {
    if (p[axis] - workspace_.min[axis] < range_ && (axis < 2 || with_floor)) {
      Eigen::Vector3d wall = p;
      wall[axis] = workspace_.min[axis];
      add({wall, 0});
    }
    if (workspace_.max[axis] - p[axis] < range_) {
      Eigen::Vector3d wall = p;
      wall[axis] = workspace_.max[axis];
      add({wall, 0});
    }
  }
}

}  // namespace lf::control
