#include "clients/missiond/mission_region.hpp"

namespace lf::missions {

Region default_region(const scenario::Scenario& fleet) {
  const world::Workspace& workspace = fleet.workspace;
  const Vec3 inset = Vec3::Constant(fleet.agent_radius);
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

}  // namespace lf::missions
