#include "bench/tracking_executor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lf::bench {

using planner::Path;
using planner::Vec3;

void DispatchedPlan::dispatch(std::vector<Path> paths) {
  paths_ = std::move(paths);
  step_ = 0;
}

const Vec3& DispatchedPlan::next_waypoint(std::size_t robot) const {
  const Path& path = paths_[robot];
  return path[std::min<std::size_t>(step_ + 1, path.size() - 1)];
}

const Vec3& DispatchedPlan::current_waypoint(std::size_t robot) const {
  const Path& path = paths_[robot];
  return path[std::min<std::size_t>(step_, path.size() - 1)];
}

std::vector<Path> DispatchedPlan::remaining() const {
  std::vector<Path> rest;
  rest.reserve(paths_.size());
  for (const Path& path : paths_) {
    const auto from = std::min<std::size_t>(step_, path.size() - 1);
    rest.emplace_back(path.begin() + static_cast<std::ptrdiff_t>(from), path.end());
  }
  return rest;
}

TrackingExecutor::TrackingExecutor(const TrackingNoise& noise, double tick_seconds,
                                   std::uint64_t seed)
    : noise_(noise), tick_seconds_(tick_seconds), rng_(seed), gaussian_(0.0, noise.sigma) {
  if (!(tick_seconds > 0) || !std::isfinite(tick_seconds))
    throw std::invalid_argument("tracking executor: the tick (step_duration) must be positive");
}

Vec3 TrackingExecutor::tracking_error() {
  const double clip = noise_.clip_sigmas * noise_.sigma;
  // Three draws whether or not z is used, so that planar and 3-D runs share the x, y noise.
  Vec3 error;
  for (int axis = 0; axis < 3; ++axis) error[axis] = std::clamp(gaussian_(rng_), -clip, clip);
  if (!noise_.vertical) error.z() = 0;
  return error;
}

ExecutedStep TrackingExecutor::execute(DispatchedPlan& plan, const std::vector<Vec3>& positions) {
  ExecutedStep step;
  for (std::size_t robot = 0; robot < positions.size(); ++robot) {
    step.departed.push_back(plan.empty() ? positions[robot] : plan.current_waypoint(robot));
    step.commanded.push_back(plan.empty() ? positions[robot] : plan.next_waypoint(robot));
    step.executed.push_back(step.commanded.back() + tracking_error());
    step.velocities.push_back((step.commanded.back() - step.departed.back()) / tick_seconds_);
  }
  plan.advance();
  return step;
}

}  // namespace lf::bench
