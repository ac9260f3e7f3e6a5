#include "bench/pedestrian_crowd.hpp"

#include <algorithm>
#include <cmath>

namespace lf::bench {
namespace {

using planner::Vec2;
using planner::Vec3;

constexpr int kSpawnTries = 1000;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A point on side `side` (0: x = min, 1: x = max, 2: y = min, 3: y = max) of the workspace's xy
// rectangle, `offset` metres outside it, at a uniform position along the side.
Vec2 point_outside_side(std::mt19937_64& rng, const planner::Workspace& workspace, int side,
                        double offset) {
  const Vec2 lo = workspace.min.head<2>(), hi = workspace.max.head<2>();
  const int across = side / 2;  // the axis the side is perpendicular to
  const int along = 1 - across;
  Vec2 point;
  point[along] = uniform(rng, lo[along], hi[along]);
  point[across] = side % 2 == 0 ? lo[across] - offset : hi[across] + offset;
  return point;
}

}  // namespace

PedestrianCrowd::PedestrianCrowd(const planner::Workspace& workspace, const PedestrianSpec& spec,
                                 int count, std::uint64_t seed, const std::vector<Vec3>& robots,
                                 double robot_radius)
    : workspace_(workspace), spec_(spec), robot_radius_(robot_radius), rng_(seed) {
  for (int i = 0; i < count; ++i) {
    std::string id = "p";  // not "p" + ...: GCC 12 warns falsely (-Wrestrict) on that
    id += std::to_string(i);
    pedestrians_.push_back({std::move(id), Vec2::Zero(), Vec2::Zero(), 0, 0});
    enter(pedestrians_.back(), 0, robots);
  }
}

void PedestrianCrowd::advance(double dt, int tick, const std::vector<Vec3>& robots) {
  for (Pedestrian& pedestrian : pedestrians_) {
    pedestrian.position += pedestrian.velocity * dt;
    pedestrian.remaining -= pedestrian.velocity.norm() * dt;
    if (pedestrian.remaining <= 0) enter(pedestrian, tick, robots);
  }
}

// From a random side to a random point of the opposite one, both spawn_gap outside the
// workspace, so the crossing starts and ends with the whole cylinder out of it.
void PedestrianCrowd::enter(Pedestrian& pedestrian, int tick, const std::vector<Vec3>& robots) {
  const double offset = spec_.radius + spec_.spawn_gap;
  for (int attempt = 0; attempt < kSpawnTries; ++attempt) {
    const int side = std::uniform_int_distribution<int>(0, 3)(rng_);
    const Vec2 from = point_outside_side(rng_, workspace_, side, offset);
    const Vec2 to = point_outside_side(rng_, workspace_, side ^ 1, offset);
    const double speed = uniform(rng_, spec_.min_speed, spec_.max_speed);
    if (!clear_of_robots(from, robots) && attempt + 1 < kSpawnTries) continue;
    pedestrian.position = from;
    pedestrian.velocity = (to - from).normalized() * speed;
    pedestrian.remaining = (to - from).norm();
    pedestrian.entered_tick = tick;
    return;
  }
}

bool PedestrianCrowd::clear_of_robots(const Vec2& spawn, const std::vector<Vec3>& robots) const {
  const double needed = spec_.radius + robot_radius_ + spec_.spawn_clearance;
  return std::all_of(robots.begin(), robots.end(),
                     [&](const Vec3& robot) { return (robot.head<2>() - spawn).norm() >= needed; });
}

std::vector<planner::MovingObstacle> PedestrianCrowd::moving_obstacles() const {
  std::vector<planner::MovingObstacle> obstacles;
  for (const Pedestrian& pedestrian : pedestrians_) {
    const planner::CylinderObstacle shape{pedestrian.position, spec_.radius, spec_.z_min,
                                          spec_.z_max};
    planner::MovingObstacle obstacle;
    obstacle.id = pedestrian.id;
    obstacle.shape = shape;
    obstacle.velocity = Vec3(pedestrian.velocity.x(), pedestrian.velocity.y(), 0);
    obstacle.radius_growth = spec_.radius_growth;
    obstacles.push_back(std::move(obstacle));
  }
  return obstacles;
}

Vec3 PedestrianCrowd::direction_to(std::size_t i, const Vec3& p) const {
  const Vec2 to_axis = pedestrians_[i].position - p.head<2>();
  const double axis_distance = to_axis.norm();
  // p to the nearest point of the solid: the horizontal part reaches the side, the vertical the
  // cap or the floor of the cylinder (each zero when p is within that extent already).
  const double inward = std::max(axis_distance - spec_.radius, 0.0);
  const Vec2 horizontal =
      axis_distance > 0 ? Vec2(to_axis * (inward / axis_distance)) : Vec2::Zero();
  const double vertical = std::clamp(p.z(), spec_.z_min, spec_.z_max) - p.z();
  const Vec3 to_nearest(horizontal.x(), horizontal.y(), vertical);
  if (to_nearest.norm() > 0) return to_nearest.normalized();
  if (axis_distance > 0) return Vec3(to_axis.x(), to_axis.y(), 0) / axis_distance;
  return Vec3::Zero();
}

double PedestrianCrowd::surface_distance(std::size_t i, const Vec3& p) const {
  const double radial =
      std::max((p.head<2>() - pedestrians_[i].position).norm() - spec_.radius, 0.0);
  const double vertical = std::max({spec_.z_min - p.z(), p.z() - spec_.z_max, 0.0});
  return std::hypot(radial, vertical);
}

}  // namespace lf::bench
