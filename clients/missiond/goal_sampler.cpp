#include "clients/missiond/goal_sampler.hpp"

#include <algorithm>
#include <utility>

namespace lf::missions {

GoalSampler::GoalSampler(const scenario::Scenario& fleet, const Region& region, std::uint64_t seed,
                         SamplerOptions options)
    : region_(region),
      // Only "at least the clearance?" is asked, so the distance may saturate just above it.
      obstacles_(fleet.workspace, fleet.obstacles, fleet.octomap.get(),
                 fleet.agent_radius + options.clearance_margin + 0.1),
      spacing_(2 * fleet.agent_radius + options.spacing_margin),
      clearance_(fleet.agent_radius + options.clearance_margin),
      min_travel_(options.min_travel < 0 ? 2 * fleet.agent_radius : options.min_travel),
      attempts_(std::max(1, options.attempts)),
      random_(seed),
      reachable_(std::move(options.reachable)) {}

bool GoalSampler::goal_valid(const Vec3& p, const std::vector<Vec3>& occupied) const {
  if (!region_.contains(p)) return false;
  if (std::any_of(occupied.begin(), occupied.end(),
                  [&](const Vec3& q) { return (p - q).norm() < spacing_; }))
    return false;
  return obstacles_(p, clearance_) >= clearance_;
}

std::optional<Vec3> GoalSampler::sample(const std::optional<Vec3>& from,
                                        const std::vector<Vec3>& occupied) {
  for (int attempt = 0; attempt < attempts_; ++attempt) {
    const Vec3 p = draw();
    const bool too_near = from && attempt < attempts_ / 2 && (p - *from).norm() < min_travel_;
    if (!too_near && goal_valid(p, occupied) && reachable(p)) return p;
  }
  return std::nullopt;
}

bool GoalSampler::reachable(const Vec3& p) {
  if (!reachable_ || reachable_(p)) return true;
  ++unreachable_candidates_;
  return false;
}

double GoalSampler::uniform(double low, double high) {
  if (!(high > low)) return low;
  const double unit = static_cast<double>(random_() >> 11) * 0x1.0p-53;  // [0, 1)
  return low + (high - low) * unit;
}

Vec3 GoalSampler::draw() {
  // Evaluated in x, y, z order on purpose: the sequence must not depend on argument order.
  const double x = uniform(region_.min.x(), region_.max.x());
  const double y = uniform(region_.min.y(), region_.max.y());
  const double z = uniform(region_.min.z(), region_.max.z());
  return {x, y, z};
}

}  // namespace lf::missions
