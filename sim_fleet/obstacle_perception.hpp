// What a perception system would tell lf-server of the scripted obstacles: report_obstacles
// (docs/api.md) with each one's shape now, its velocity and a time to live, centres optionally
// noisy.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "fleet_api/api_requests.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

namespace lf::sim {

struct PerceptionParams {
  std::int64_t ttl_ms = 1000;   // a silent perception's obstacles expire this long after a report
  double position_noise_m = 0;  // Gaussian, per axis of the centre (x, y for cylinders)
  std::uint64_t seed = 0;       // of the noise
};

class ObstaclePerception {
 public:
  // Throws std::invalid_argument for a ttl outside 1 ms to one day or a negative noise.
  explicit ObstaclePerception(const PerceptionParams& params);

  // One report_obstacles of `obstacles` (FleetSimulator::moving_obstacles(): shapes now and
  // velocities); the velocity is sent exact, the centre with the noise. Empty in, empty out.
  api::ReportObstaclesRequest report(const std::vector<MovingObstacleSighting>& obstacles);

  const PerceptionParams& params() const { return params_; }

 private:
  double noise();

  PerceptionParams params_;
  std::mt19937_64 random_;
};

}  // namespace lf::sim
