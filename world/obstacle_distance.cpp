#include "world/obstacle_distance.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

namespace lf::world {

double distance_to(const SphereObstacle& sphere, const Vec3& p) {
  return std::max(0.0, (p - sphere.center).norm() - sphere.radius);
}

double distance_to(const CylinderObstacle& cylinder, const Vec3& p) {
  const double radial = std::max(0.0, (p.head<2>() - cylinder.center).norm() - cylinder.radius);
  const double axial = std::max({0.0, cylinder.z_min - p.z(), p.z() - cylinder.z_max});
  return std::sqrt(radial * radial + axial * axial);  // not hypot: no overflow here, 5x faster
}

double distance_to(const BoxObstacle& box, const Vec3& p) {
  return (box.min - p).cwiseMax(p - box.max).cwiseMax(0.0).norm();
}

Vec3 nearest_point(const SphereObstacle& sphere, const Vec3& p) {
  const Vec3 offset = p - sphere.center;
  const double distance = offset.norm();
  return distance <= sphere.radius ? p : Vec3(sphere.center + offset * (sphere.radius / distance));
}

Vec3 nearest_point(const CylinderObstacle& cylinder, const Vec3& p) {
  Vec2 radial = p.head<2>() - cylinder.center;
  const double off_axis = radial.norm();
  if (off_axis > cylinder.radius) radial *= cylinder.radius / off_axis;
  return {cylinder.center.x() + radial.x(), cylinder.center.y() + radial.y(),
          std::clamp(p.z(), cylinder.z_min, cylinder.z_max)};
}

Vec3 nearest_point(const BoxObstacle& box, const Vec3& p) {
  return p.cwiseMax(box.min).cwiseMin(box.max);
}

namespace {

ObstacleDistance::Bounds bounds_of(const Obstacle& obstacle) {
  struct Visitor {
    ObstacleDistance::Bounds operator()(const SphereObstacle& s) const {
      return {s.center.array() - s.radius, s.center.array() + s.radius};
    }
    ObstacleDistance::Bounds operator()(const CylinderObstacle& c) const {
      return {Vec3(c.center.x() - c.radius, c.center.y() - c.radius, c.z_min),
              Vec3(c.center.x() + c.radius, c.center.y() + c.radius, c.z_max)};
    }
    ObstacleDistance::Bounds operator()(const BoxObstacle& b) const { return {b.min, b.max}; }
  };
  return std::visit(Visitor{}, obstacle);
}

}  // namespace

ObstacleDistance::ObstacleDistance(const Workspace& workspace,
                                   const std::vector<Obstacle>& obstacles,
                                   const octomap::OcTree* map, double cap)
    : primitives_(obstacles), cap_(cap) {
  for (const auto& obstacle : primitives_) bounds_.push_back(bounds_of(obstacle));
  bucket_primitives(workspace);
  if (map == nullptr) return;
  std::vector<Vec3> centres;
  const auto& tree = *map;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = it.getSize() / 2;
    const Vec3 centre(it.getX(), it.getY(), it.getZ());
    leaves_.push_back({centre.array() - half, centre.array() + half});
    bounds_.push_back({leaves_.back().min, leaves_.back().max});
    centres.push_back(centre);
    leaf_half_diagonal_ = std::max(leaf_half_diagonal_, half * std::sqrt(3.0));
  }
  if (!centres.empty()) leaf_centres_ = std::make_unique<PointIndex>(std::move(centres));
}

void ObstacleDistance::bucket_primitives(const Workspace& workspace) {
  bucket_size_ = std::max(0.25, 2 * cap_);
  bucket_origin_ = workspace.min;
  const Vec3 extent = workspace.max - workspace.min;
  for (int axis = 0; axis < 3; ++axis) {
    bucket_count_[axis] = std::max(1, static_cast<int>(std::ceil(extent[axis] / bucket_size_)));
  }
  buckets_.assign(static_cast<std::size_t>(bucket_count_[0]) * bucket_count_[1] * bucket_count_[2],
                  {});
  for (std::uint32_t i = 0; i < primitives_.size(); ++i) {
    std::array<int, 3> lo{}, hi{};
    for (int axis = 0; axis < 3; ++axis) {
      auto cell = [&](double v) {
        return std::clamp(static_cast<int>(std::floor((v - bucket_origin_[axis]) / bucket_size_)),
                          0, bucket_count_[axis] - 1);
      };
      lo[axis] = cell(bounds_[i].min[axis] - cap_);
      hi[axis] = cell(bounds_[i].max[axis] + cap_);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x)
          buckets_[(static_cast<std::size_t>(z) * bucket_count_[1] + y) * bucket_count_[0] + x]
              .push_back(i);
  }
}

const std::vector<std::uint32_t>* ObstacleDistance::primitives_near(const Vec3& p) const {
  std::array<int, 3> cell{};
  for (int axis = 0; axis < 3; ++axis) {
    cell[axis] = static_cast<int>(std::floor((p[axis] - bucket_origin_[axis]) / bucket_size_));
    // Points beyond the workspace have no bucket; the caller then checks every primitive.
    if (cell[axis] < 0 || cell[axis] >= bucket_count_[axis]) return nullptr;
  }
  return &buckets_[(static_cast<std::size_t>(cell[2]) * bucket_count_[1] + cell[1]) *
                       bucket_count_[0] +
                   cell[0]];
}

double ObstacleDistance::operator()(const Vec3& p, double enough) const {
  double best = std::min(cap_, enough);
  auto consider = [&](const Obstacle& obstacle) {
    best = std::min(best,
                    std::visit([&](const auto& shape) { return distance_to(shape, p); }, obstacle));
  };
  if (const auto* near = primitives_near(p)) {
    for (std::uint32_t i : *near) consider(primitives_[i]);
  } else {
    for (const auto& obstacle : primitives_) consider(obstacle);
  }
  if (leaf_centres_) best = std::min(best, map_distance(p, best));
  return best;
}

namespace {

ObstacleDistance::Nearby nearby_solid(const Obstacle& obstacle, const Vec3& p) {
  if (const auto* sphere = std::get_if<SphereObstacle>(&obstacle))
    return {sphere->center, sphere->radius};
  if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
    if (p.z() >= cylinder->z_min && p.z() <= cylinder->z_max)
      return {Vec3(cylinder->center.x(), cylinder->center.y(), p.z()), cylinder->radius,
              std::nullopt, true};
    return {nearest_point(*cylinder, p), 0, std::nullopt};
  }
  const BoxObstacle& box = std::get<BoxObstacle>(obstacle);
  return {nearest_point(box, p), 0, box};
}

}  // namespace

void ObstacleDistance::solids_within(const Vec3& p, double radius, std::vector<Nearby>& out) const {
  const double limit = std::min(radius, cap_);
  auto consider = [&](const Obstacle& obstacle) {
    const Nearby solid = nearby_solid(obstacle, p);
    if ((solid.point - p).norm() - solid.radius <= limit) out.push_back(solid);
  };
  if (const auto* near = primitives_near(p)) {
    for (std::uint32_t i : *near) consider(primitives_[i]);
  } else {
    for (const auto& obstacle : primitives_) consider(obstacle);
  }
  if (!leaf_centres_) return;
  leaf_centres_->for_each_within(p, limit + leaf_half_diagonal_, [&](std::uint32_t i, double) {
    const Vec3 q = nearest_point(leaves_[i], p);
    if ((q - p).squaredNorm() <= limit * limit) out.push_back({q, 0, leaves_[i]});
  });
}

double ObstacleDistance::map_distance(const Vec3& p, double cap) const {
  // Any leaf closer than cap has its centre within cap plus its half diagonal.
  double best = cap;
  leaf_centres_->for_each_within(p, cap + leaf_half_diagonal_, [&](std::uint32_t i, double) {
    best = std::min(best, distance_to(leaves_[i], p));
  });
  return best;
}

}  // namespace lf::world
