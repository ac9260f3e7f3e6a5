#include "clients/missiond/mission_region.hpp"

#include <algorithm>

namespace lf::missions {

Region default_region(const scenario::Scenario& fleet) {
  const world::Workspace& workspace = fleet.workspace;
  // A mixed fleet's smallest robot may go furthest; the sampler keeps each robot to its own.
  double smallest = fleet.agent_radius;
  for (const scenario::Scenario::Agent& agent : fleet.agents)
    smallest = std::min(smallest, agent.radius.value_or(fleet.agent_radius));
  const Vec3 inset = Vec3::Constant(smallest);
  Region region{workspace.min + inset, workspace.max - inset};
  if (workspace.planar()) region.min.z() = region.max.z() = workspace.min.z();
  return region;
}

std::optional<Region> clip_region(const Region& wanted, const scenario::Scenario& fleet) {
  const Region allowed = default_region(fleet);
  Region clipped{wanted.min.cwiseMax(allowed.min), wanted.max.cwiseMin(allowed.max)};
  if (fleet.workspace.planar()) clipped.min.z() = clipped.max.z() = allowed.min.z();
  if ((clipped.min.array() > clipped.max.array()).any()) return std::nullopt;
  return clipped;
}

std::optional<Region> disc_region(const Disc& disc, double z, const scenario::Scenario& fleet) {
  const Region allowed = default_region(fleet);
  const Vec3 half(disc.radius, disc.radius, 0);
  Region region{Vec3(disc.x, disc.y, z) - half, Vec3(disc.x, disc.y, z) + half, disc};
  if (fleet.workspace.planar()) region.min.z() = region.max.z() = allowed.min.z();
  if ((region.min.array() < allowed.min.array()).any() ||
      (region.max.array() > allowed.max.array()).any())
    return std::nullopt;
  return region;
}

}  // namespace lf::missions
