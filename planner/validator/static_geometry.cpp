// StaticGeometry: exact swept-sphere clearance against the analytic primitives and, through FCL
// confirmed by an exact per-leaf check, against the occupied leaves of the instance's OctoMap.
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "planner/validator/tolerances.hpp"
#include "planner/validator/validator.hpp"
#include "world/segment_distance.hpp"

namespace lf::planner {
namespace {

// FCL's capsule-box test (libccd MPR) can miss penetrations shallower than about 1e-7 m, so FCL
// is asked with a capsule grown by this margin and only its hits are confirmed exactly.
constexpr double kFclMargin = 1e-4;

// The map wrapped for FCL, plus the metric bounds of its known space for a cheap reject.
class MapCollider {
 public:
  explicit MapCollider(const std::shared_ptr<const octomap::OcTree>& map) : map_(map), tree_(map) {
    // FCL prunes inner nodes it deems free (log-odds <= free threshold) and, without cost
    // queries, also "uncertain" ones. OctoMap inner nodes hold their children's maximum, so any
    // node below the occupancy threshold has no occupied leaf under it. FCL's default free
    // threshold (log-odds 0) equals the occupancy threshold of a 0.5 map, which would wrongly
    // prune a parent whose occupied leaves sit exactly at 0; probability 0 (log-odds -inf)
    // leaves all pruning to the exact "not occupied" test.
    tree_.setFreeThres(0.0);
    map->getMetricMin(known_min_.x(), known_min_.y(), known_min_.z());
    map->getMetricMax(known_max_.x(), known_max_.y(), known_max_.z());
  }

  // True when some occupied leaf is closer than radius to segment a-b.
  bool collides(const Vec3& a, const Vec3& b, double radius) const {
    const Vec3 margin = Vec3::Constant(radius);
    const Vec3 low = (a.cwiseMin(b) - margin).cwiseMax(known_min_);
    const Vec3 high = (a.cwiseMax(b) + margin).cwiseMin(known_max_);
    if ((low.array() > high.array()).any()) return false;  // outside the known space
    return fcl_touches(a, b, radius + kFclMargin) && occupied_leaf_within(a, b, radius, low, high);
  }

 private:
  bool fcl_touches(const Vec3& a, const Vec3& b, double radius) const {
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = 0.5 * (a + b);
    const Vec3 axis = b - a;
    const double length = axis.norm();
    if (length == 0) return fcl_touches(fcl::Sphere<double>(radius), pose);
    // FCL capsules lie along their local z axis, centred on the origin.
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
    return fcl_touches(fcl::Capsule<double>(radius, length), pose);
  }

  // Discrete collide only: FCL's continuous collision against octrees reports nothing.
  bool fcl_touches(const fcl::CollisionGeometry<double>& shape,
                   const fcl::Transform3d& pose) const {
    const fcl::CollisionRequest<double> request;  // boolean answer, one contact is enough
    fcl::CollisionResult<double> result;
    fcl::collide(&tree_, fcl::Transform3d::Identity(), &shape, pose, request, result);
    return result.isCollision();
  }

  // Exact check of the occupied leaves (each a cube of its own, possibly pruned, size) that
  // overlap the box [low, high] around the segment.
  bool occupied_leaf_within(const Vec3& a, const Vec3& b, double radius, const Vec3& low,
                            const Vec3& high) const {
    const octomap::point3d bbx_min(low.x(), low.y(), low.z());
    const octomap::point3d bbx_max(high.x(), high.y(), high.z());
    for (auto leaf = map_->begin_leafs_bbx(bbx_min, bbx_max), end = map_->end_leafs_bbx();
         leaf != end; ++leaf) {
      if (!map_->isNodeOccupied(*leaf)) continue;
      const Vec3 center(leaf.getX(), leaf.getY(), leaf.getZ());
      const Vec3 half_size = Vec3::Constant(leaf.getSize() / 2);
      const Obstacle cube = BoxObstacle{center - half_size, center + half_size};
      if (world::validation::segment_distance(cube, a, b) < radius) return true;
    }
    return false;
  }

  std::shared_ptr<const octomap::OcTree> map_;
  fcl::OcTree<double> tree_;
  Vec3 known_min_;
  Vec3 known_max_;
};

}  // namespace

struct StaticGeometry::Impl {
  std::vector<Obstacle> obstacles;
  std::optional<MapCollider> map;

  bool primitives_clear(const Vec3& a, const Vec3& b, double radius) const {
    for (const Obstacle& obstacle : obstacles) {
      if (world::validation::bounds_separated(obstacle, a, b, radius)) continue;
      if (world::validation::segment_distance(obstacle, a, b) <
          radius - validation::kClearanceTolerance)
        return false;
    }
    return true;
  }

  bool map_clear(const Vec3& a, const Vec3& b, double radius) const {
    // Shrinking the swept sphere by the tolerance accepts distances in [r - tol, r).
    const double shrunk_radius = radius - validation::kClearanceTolerance;
    return !map || shrunk_radius <= 0 || !map->collides(a, b, shrunk_radius);
  }
};

StaticGeometry::StaticGeometry(const Instance& instance) : impl_(std::make_unique<Impl>()) {
  impl_->obstacles = instance.obstacles;
  if (instance.octomap) impl_->map.emplace(instance.octomap);
}

AgentGeometry::AgentGeometry(const Instance& instance) {
  geometries_.emplace_back(instance);
  std::vector<double> tops{std::numeric_limits<double>::quiet_NaN()};  // per geometry
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    if (instance.kind_of(i) != RobotKind::ground || instance.workspace.planar()) {
      index_.push_back(0);
      continue;
    }
    const double top = std::max(instance.agents[i].goal.z(), instance.body_of(i).height);
    const auto found = std::find(tops.begin(), tops.end(), top);
    index_.push_back(static_cast<std::size_t>(found - tops.begin()));
    if (found != tops.end()) continue;
    Instance footprints = instance;
    footprints.obstacles =
        world::ground_footprints(instance.obstacles, instance.workspace.min.z(), top);
    geometries_.emplace_back(footprints);
    tops.push_back(top);
  }
}

StaticGeometry::~StaticGeometry() = default;
StaticGeometry::StaticGeometry(StaticGeometry&&) noexcept = default;
StaticGeometry& StaticGeometry::operator=(StaticGeometry&&) noexcept = default;

bool StaticGeometry::segment_clear(const Vec3& a, const Vec3& b, double radius) const {
  // Nothing can be proven clear about non-finite input.
  if (!a.allFinite() || !b.allFinite() || !std::isfinite(radius)) return false;
  return impl_->primitives_clear(a, b, radius) && impl_->map_clear(a, b, radius);
}

}  // namespace lf::planner
