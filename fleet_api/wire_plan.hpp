// A Plan sample in its IDL C form, ready for dds_write, that owns its waypoint buffer.
// WirePlan is what to_wire(PlanMessage) returns: the C struct points into the owned vector.
#pragma once

#include <vector>

#include "fleet_api/lf_fleet.h"

namespace lf::dds {

class WirePlan {
 public:
  // `header` holds every field but the waypoints, which point into `waypoints` from now on.
  WirePlan(const lf_dds_Plan& header, std::vector<lf_dds_Vector3> waypoints);

  // Moving a vector keeps its buffer, so moves leave sample() valid; copies would not.
  WirePlan(WirePlan&&) noexcept = default;
  WirePlan& operator=(WirePlan&&) noexcept = default;
  WirePlan(const WirePlan&) = delete;
  WirePlan& operator=(const WirePlan&) = delete;

  const lf_dds_Plan& sample() const { return sample_; }

 private:
  std::vector<lf_dds_Vector3> waypoints_;
  lf_dds_Plan sample_;
};

}  // namespace lf::dds
