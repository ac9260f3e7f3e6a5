// How far a straight walk on the floor stays from the static obstacles: the 2-D distance from a
// segment to the footprint of each obstacle that reaches into the walker's height band.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "world/shapes.hpp"

namespace lf::sim {

// The band of heights a walker occupies, [z_min, z_max].
struct HeightBand {
  double z_min = 0;
  double z_max = 0;
};

// 2-D distance from segment a-b to the obstacle's footprint (spheres and cylinders as discs,
// boxes as rectangles), 0 when it crosses it; +infinity when the obstacle lies wholly above or
// below the band.
double footprint_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          const world::Obstacle& obstacle, const HeightBand& band);

// The smallest footprint_distance over the obstacles; +infinity for none.
double footprint_clearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const std::vector<world::Obstacle>& obstacles, const HeightBand& band);

// 2-D distance from point p to segment a-b.
double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b);

}  // namespace lf::sim
