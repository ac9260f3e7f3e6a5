// Exact distance from a point to the static obstacles: analytic primitives plus OctoMap leaves.
// The ground truth for clearance of the planner, the agents' safety filter and the mission daemon;
// the planner's field in planner/clearance_field.hpp bounds it cheaply.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "world/point_index.hpp"
#include "world/shapes.hpp"

namespace octomap {
class OcTree;
}

namespace lf::world {

double distance_to(const SphereObstacle& sphere, const Vec3& p);
double distance_to(const CylinderObstacle& cylinder, const Vec3& p);
double distance_to(const BoxObstacle& box, const Vec3& p);

// The point of the solid nearest to p (p itself when inside).
Vec3 nearest_point(const SphereObstacle& sphere, const Vec3& p);
Vec3 nearest_point(const CylinderObstacle& cylinder, const Vec3& p);
Vec3 nearest_point(const BoxObstacle& box, const Vec3& p);

class ObstacleDistance {
 public:
  // `cap` bounds every answer: distances beyond it are reported as `cap`, which keeps map queries
  // local. Choose it above the largest clearance any check needs.
  // The workspace buckets the primitives; `map` (may be null) adds its occupied leaves.
  ObstacleDistance(const Workspace& workspace, const std::vector<Obstacle>& obstacles,
                   const octomap::OcTree* map, double cap);

  double cap() const { return cap_; }
  // Distance from p to the nearest obstacle solid (0 inside one), at most min(cap(), enough):
  // callers that only compare against `enough` save the map search beyond it.
  double operator()(const Vec3& p, double enough = std::numeric_limits<double>::infinity()) const;
  // A solid near a point, for filters that keep clear of each: a sphere's centre, or a
  // cylinder's axis at the point's height, with their radius (keeping clear of it keeps clear of
  // the curved surface exactly); for anything else its nearest point, with radius 0.
  struct Nearby {
    Vec3 point;
    double radius = 0;
    // The solid itself when it is a box (a box obstacle or a map leaf): its nearest point slides
    // along it, and a filter may keep clear of the whole box.
    std::optional<BoxObstacle> box = std::nullopt;
    // The point is on a cylinder's upright axis, at the point's height: only the distance across
    // the axis counts (moving up or down beside the cylinder gains nothing).
    bool upright_axis = false;
  };
  // Appends to `out` every obstacle solid (primitive or map leaf) whose surface is within
  // `radius` <= cap() of p.
  void solids_within(const Vec3& p, double radius, std::vector<Nearby>& out) const;
  std::size_t primitive_count() const { return primitives_.size(); }
  // Axis-aligned bounds of every obstacle, so a field updates only the cells near each one.
  struct Bounds {
    Vec3 min;
    Vec3 max;
  };
  const std::vector<Bounds>& bounds() const { return bounds_; }

 private:
  double map_distance(const Vec3& p, double cap) const;

  void bucket_primitives(const Workspace& workspace);
  const std::vector<std::uint32_t>* primitives_near(const Vec3& p) const;

  std::vector<Obstacle> primitives_;
  // A coarse grid over the workspace listing, per cell, the primitives within cap of it, so a
  // query evaluates only those (a few, instead of every pole in a large arena).
  Vec3 bucket_origin_;
  double bucket_size_ = 1;
  std::array<int, 3> bucket_count_{1, 1, 1};
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::vector<BoxObstacle> leaves_;  // occupied OctoMap leaves as cubes
  std::unique_ptr<PointIndex> leaf_centres_;
  double leaf_half_diagonal_ = 0;  // of the largest leaf, to widen radius queries
  double cap_;
  std::vector<Bounds> bounds_;
};

}  // namespace lf::world
