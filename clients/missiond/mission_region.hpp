// The box in which a mission places goals: by default the fleet's workspace shrunk by the robot
// radius, the set of centres the server accepts (docs/api.md set_goals).
#pragma once

#include <cmath>
#include <optional>

#include "clients/missiond/mission_types.hpp"
#include "scenario/scenario.hpp"

namespace lf::missions {

// A horizontal disc goals must also lie in (lf-missiond --goal-disc): the LF paper's navigation
// study samples its goals "from a 2-D circle of radius 2 m" (clients/README.md says how it is
// read).
struct Disc {
  double x = 0, y = 0;  // centre, m
  double radius = 0;    // m
};

struct Region {
  Region() = default;
  Region(const Vec3& min_corner, const Vec3& max_corner, std::optional<Disc> in_disc = {})
      : min(min_corner), max(max_corner), disc(in_disc) {}

  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  std::optional<Disc> disc;  // none: the whole box; else the box is the disc's bounding square

  bool contains(const Vec3& p) const {
    if (disc && std::hypot(p.x() - disc->x, p.y() - disc->y) > disc->radius) return false;
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  Vec3 centre() const { return (min + max) / 2; }
  Vec3 extent() const { return max - min; }
};

// The workspace shrunk by agent_radius (a mixed fleet's smallest radius) on every side; a planar
// workspace keeps its one z.
Region default_region(const scenario::Scenario& fleet);

// The disc's bounding square at height z, with the disc; nullopt when the disc does not lie
// inside default_region(fleet) (a planar fleet's z is its plane's).
std::optional<Region> disc_region(const Disc& disc, double z, const scenario::Scenario& fleet);

// `wanted` clipped to default_region(fleet), with z fixed to the plane for planar fleets; nullopt
// when nothing of it remains (the server would refuse every goal).
std::optional<Region> clip_region(const Region& wanted, const scenario::Scenario& fleet);

}  // namespace lf::missions
