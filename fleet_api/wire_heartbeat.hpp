// A ServerHeartbeat sample in its IDL C form, ready for dds_write, that owns its obstacle buffer.
// WireHeartbeat is what to_wire(ServerHeartbeat) returns: the C struct points into the owned
// vector.
#pragma once

#include <vector>

#include "fleet_api/lf_fleet.h"

namespace lf::dds {

class WireHeartbeat {
 public:
  // `header` holds every field but the obstacles, which point into `obstacles` from now on.
  WireHeartbeat(const lf_dds_ServerHeartbeat& header, std::vector<lf_dds_ObstacleState> obstacles);

  // Moving a vector keeps its buffer, so moves leave sample() valid; copies would not.
  WireHeartbeat(WireHeartbeat&&) noexcept = default;
  WireHeartbeat& operator=(WireHeartbeat&&) noexcept = default;
  WireHeartbeat(const WireHeartbeat&) = delete;
  WireHeartbeat& operator=(const WireHeartbeat&) = delete;

  const lf_dds_ServerHeartbeat& sample() const { return sample_; }

 private:
  std::vector<lf_dds_ObstacleState> obstacles_;
  lf_dds_ServerHeartbeat sample_;
};

}  // namespace lf::dds
