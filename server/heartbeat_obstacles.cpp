#include "server/heartbeat_obstacles.hpp"

#include <algorithm>
#include <variant>

#include "fleet_api/lf_fleet.h"

namespace lf::server {
namespace {

constexpr fleet::TimeNs kNsPerMs = 1'000'000;

double within_bound(double extent) {
  return std::min(extent, static_cast<double>(lf_dds_OBSTACLE_MAX_EXTENT));
}

bool live_at(const ReportedObstacle& obstacle, TimeMs now) {
  return !obstacle.expires_ms || *obstacle.expires_ms > now;
}

// Moving ones first, then by id.
bool carried_before(const ReportedObstacle* a, const ReportedObstacle* b) {
  if (a->moving() != b->moving()) return a->moving();
  return a->id < b->id;
}

}  // namespace

fleet::ObstacleState obstacle_state(const ReportedObstacle& obstacle) {
  fleet::ObstacleState state;
  state.id = obstacle.id;
  state.stamp = obstacle.updated_ms * kNsPerMs;
  state.velocity = obstacle.velocity;
  if (const auto* sphere = std::get_if<planner::SphereObstacle>(&obstacle.shape)) {
    state.shape = fleet::ObstacleShape::sphere;
    state.center = sphere->center;
    state.radius = within_bound(sphere->radius);
  } else if (const auto* cylinder = std::get_if<planner::CylinderObstacle>(&obstacle.shape)) {
    state.shape = fleet::ObstacleShape::cylinder;
    // Halves first: the sum of two large finite numbers may overflow.
    state.center = {cylinder->center.x(), cylinder->center.y(),
                    cylinder->z_min / 2 + cylinder->z_max / 2};
    state.velocity.z() = 0;
    state.radius = within_bound(cylinder->radius);
    state.z_min = cylinder->z_min;
    state.z_max = cylinder->z_max;
  } else {
    const auto& box = std::get<planner::BoxObstacle>(obstacle.shape);
    state.shape = fleet::ObstacleShape::box;
    state.center = box.min / 2 + box.max / 2;
    state.half_extents =
        (box.max / 2 - box.min / 2).unaryExpr([](double e) { return within_bound(e); });
  }
  return state;
}

HeartbeatObstacles heartbeat_obstacles(const std::vector<ReportedObstacle>& reported, TimeMs now,
                                       std::size_t bound) {
  HeartbeatObstacles result;
  std::vector<const ReportedObstacle*> live;
  for (const ReportedObstacle& obstacle : reported) {
    if (!live_at(obstacle, now)) continue;
    live.push_back(&obstacle);
    if (obstacle.expires_ms && (!result.next_expiry || *obstacle.expires_ms < *result.next_expiry))
      result.next_expiry = obstacle.expires_ms;
  }
  result.live = live.size();
  const std::size_t carried = std::min(bound, live.size());
  std::partial_sort(live.begin(), live.begin() + static_cast<std::ptrdiff_t>(carried), live.end(),
                    carried_before);
  result.carried.reserve(carried);
  for (std::size_t i = 0; i < carried; ++i) result.carried.push_back(obstacle_state(*live[i]));
  return result;
}

}  // namespace lf::server
