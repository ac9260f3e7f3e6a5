#include "sim_fleet/random_pedestrians.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <random>
#include <stdexcept>

#include "sim_fleet/footprint_clearance.hpp"
#include "sim_fleet/seed_streams.hpp"

namespace lf::sim {
namespace {

constexpr int kLoopAttempts = 100;
constexpr int kPointAttempts = 100;
constexpr std::size_t kLoopPoints = 4;

// Where pedestrian centres may lie: the workspace shrunk by the radius, in x and y.
struct Floor {
  Eigen::Vector2d min;
  Eigen::Vector2d max;
};

class LoopDrawer {
 public:
  LoopDrawer(const scenario::Scenario& environment, const RandomPedestrianParams& params,
             const Floor& floor, std::uint64_t seed)
      : environment_(environment),
        params_(params),
        floor_(floor),
        band_{environment.workspace.min.z(), environment.workspace.min.z() + params.height},
        random_(seed) {}

  std::optional<std::vector<Eigen::Vector2d>> draw() {
    const int axis = coin() ? 1 : 0;  // crossing along x (sides x = min, max) or along y
    const bool start_high = coin();
    std::vector<Eigen::Vector2d> loop;
    for (std::size_t k = 0; k < kLoopPoints; ++k) {
      const bool high = start_high != (k % 2 == 1);
      const bool closes = k + 1 == kLoopPoints;
      std::optional<Eigen::Vector2d> point;
      for (int attempt = 0; attempt < kPointAttempts && !point; ++attempt) {
        const Eigen::Vector2d candidate = near_side(axis, high);
        const bool from_previous =
            loop.empty() ? clear_of_robot_starts(candidate) : clear(loop.back(), candidate);
        if (from_previous && (!closes || clear(candidate, loop.front()))) point = candidate;
      }
      if (!point) return std::nullopt;
      loop.push_back(*point);
    }
    return loop;
  }

 private:
  bool coin() { return std::bernoulli_distribution(0.5)(random_); }

  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random_);
  }

  Eigen::Vector2d near_side(int axis, bool high) {
    const int along = 1 - axis;
    const double extent = floor_.max[axis] - floor_.min[axis];
    const double depth = uniform(0, std::min(params_.band_depth, extent / 5));
    Eigen::Vector2d point;
    point[axis] = high ? floor_.max[axis] - depth : floor_.min[axis] + depth;
    point[along] = uniform(floor_.min[along], floor_.max[along]);
    return point;
  }

  bool clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return footprint_clearance(a, b, environment_.obstacles, band_) >=
           params_.radius + params_.margin;
  }

  bool clear_of_robot_starts(const Eigen::Vector2d& point) const {
    // Each robot's own radius: a mixed fleet's differ.
    return std::all_of(environment_.agents.begin(), environment_.agents.end(),
                       [&](const scenario::Scenario::Agent& agent) {
                         const double gap = params_.radius +
                                            agent.radius.value_or(environment_.agent_radius) +
                                            params_.start_gap;
                         return (agent.start.head<2>() - point).norm() >= gap;
                       });
  }

  const scenario::Scenario& environment_;
  const RandomPedestrianParams& params_;
  Floor floor_;
  HeightBand band_;
  std::mt19937_64 random_;
};

void check(const RandomPedestrianParams& params) {
  if (!(params.speed >= 0 && params.speed <= scenario::kMaxPedestrianSpeed)) {
    throw std::invalid_argument("pedestrian speed must be from 0 to 10 m/s");
  }
  if (!(params.max_acceleration >= 0 &&
        params.max_acceleration <= scenario::kMaxPedestrianAcceleration)) {
    throw std::invalid_argument("pedestrian max_acceleration must be from 0 to 20 m/s^2");
  }
  if (!(params.radius > 0 && params.radius <= scenario::kMaxPedestrianRadius)) {
    throw std::invalid_argument("pedestrian radius must be positive and at most 10 m");
  }
  if (!(params.height > 0) || !(params.margin >= 0) || !(params.band_depth >= 0) ||
      !(params.start_gap >= 0)) {
    throw std::invalid_argument(
        "pedestrian height must be positive, margin, band depth and start gap >= 0");
  }
}

std::string id_of(const RandomPedestrianParams& params, std::size_t i) {
  return std::string(params.id_prefix).append(std::to_string(i + 1));
}

}  // namespace

std::vector<ScriptedObstacleSpec> random_pedestrians(const scenario::Scenario& environment,
                                                     const RandomPedestrianParams& params) {
  check(params);
  const world::Workspace& workspace = environment.workspace;
  const Eigen::Vector2d inset = Eigen::Vector2d::Constant(params.radius);
  const Floor floor{workspace.min.head<2>() + inset, workspace.max.head<2>() - inset};
  if (!(floor.max.x() > floor.min.x()) || !(floor.max.y() > floor.min.y())) {
    throw std::invalid_argument("the workspace is narrower than a pedestrian in x or y");
  }
  std::vector<ScriptedObstacleSpec> pedestrians;
  for (std::size_t i = 0; i < params.count; ++i) {
    LoopDrawer drawer(environment, params, floor,
                      stream_seed(params.seed, SeedStream::random_pedestrians, i));
    std::optional<std::vector<Eigen::Vector2d>> loop;
    for (int attempt = 0; attempt < kLoopAttempts && !loop; ++attempt) loop = drawer.draw();
    if (!loop) {
      throw std::invalid_argument(std::string("no loop clear of the static obstacles found for ")
                                      .append(id_of(params, i))
                                      .append(" (a smaller radius may fit)"));
    }
    ScriptedObstacleSpec spec;
    spec.id = id_of(params, i);
    spec.kind = MovingShapeKind::cylinder;
    spec.radius = params.radius;
    spec.z_min = workspace.min.z();
    spec.z_max = workspace.min.z() + params.height;
    spec.speed = params.speed;
    spec.max_acceleration = params.max_acceleration;
    for (const Eigen::Vector2d& point : *loop) spec.waypoints.emplace_back(point.x(), point.y(), 0);
    pedestrians.push_back(std::move(spec));
  }
  return pedestrians;
}

}  // namespace lf::sim
