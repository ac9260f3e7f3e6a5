#include "fleet_api/wire_heartbeat.hpp"

#include <cstdint>
#include <utility>

namespace lf::dds {

WireHeartbeat::WireHeartbeat(const lf_dds_ServerHeartbeat& header,
                             std::vector<lf_dds_ObstacleState> obstacles)
    : obstacles_(std::move(obstacles)), sample_(header) {
  const auto count = static_cast<std::uint32_t>(obstacles_.size());
  sample_.obstacles._maximum = count;
  sample_.obstacles._length = count;
  sample_.obstacles._buffer = obstacles_.data();
  sample_.obstacles._release = false;  // the vector, not Cyclone, frees the buffer
}

}  // namespace lf::dds
