#include "sim_fleet/obstacle_perception.hpp"

#include <stdexcept>

#include "fleet_api/api_limits.hpp"
#include "sim_fleet/seed_streams.hpp"

namespace lf::sim {

ObstaclePerception::ObstaclePerception(const PerceptionParams& params)
    : params_(params), random_(stream_seed(params.seed, SeedStream::obstacle_reports)) {
  if (params.ttl_ms < 1 || params.ttl_ms > api::kMaxObstacleTtlMs) {
    throw std::invalid_argument("obstacle perception: ttl_ms must be from 1 to 86400000");
  }
  if (!(params.position_noise_m >= 0)) {
    throw std::invalid_argument("obstacle perception: position_noise_m must not be negative");
  }
}

double ObstaclePerception::noise() {
  if (params_.position_noise_m == 0) return 0;
  return std::normal_distribution<double>(0, params_.position_noise_m)(random_);
}

api::ReportObstaclesRequest ObstaclePerception::report(
    const std::vector<MovingObstacleSighting>& obstacles) {
  api::ReportObstaclesRequest request;
  for (const MovingObstacleSighting& obstacle : obstacles) {
    api::ObstacleReport entry;
    entry.id = obstacle.id;
    if (const auto* sphere = std::get_if<world::SphereObstacle>(&obstacle.shape)) {
      const Eigen::Vector3d offset(noise(), noise(), noise());
      entry.shape = api::SphereShape{sphere->center + offset, sphere->radius};
    } else {
      const auto& cylinder = std::get<world::CylinderObstacle>(obstacle.shape);
      const Eigen::Vector2d offset(noise(), noise());
      entry.shape = api::CylinderShape{cylinder.center + offset, cylinder.radius, cylinder.z_min,
                                       cylinder.z_max};
    }
    entry.velocity = obstacle.velocity;
    entry.ttl_ms = params_.ttl_ms;
    request.obstacles.push_back(std::move(entry));
  }
  return request;
}

}  // namespace lf::sim
