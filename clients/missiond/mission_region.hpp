// The box in which a mission places goals: by default the fleet's workspace shrunk by the robot
// radius, the set of centres the server accepts (docs/api.md set_goals).
#pragma once

#include <optional>

#include "clients/missiond/mission_types.hpp"
#include "scenario/scenario.hpp"

namespace lf::missions {

struct Region {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();

  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  Vec3 centre() const { return (min + max) / 2; }
  Vec3 extent() const { return max - min; }
};

// The workspace shrunk by agent_radius on every side; a planar workspace keeps its one z.
Region default_region(const scenario::Scenario& fleet);

// `wanted` clipped to default_region(fleet), with z fixed to the plane for planar fleets; nullopt
// when nothing of it remains (the server would refuse every goal).
std::optional<Region> clip_region(const Region& wanted, const scenario::Scenario& fleet);

}  // namespace lf::missions
