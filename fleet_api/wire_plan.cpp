#include "fleet_api/wire_plan.hpp"

#include <cstdint>
#include <utility>

namespace lf::dds {

WirePlan::WirePlan(const lf_dds_Plan& header, std::vector<lf_dds_Vector3> waypoints)
    : waypoints_(std::move(waypoints)), sample_(header) {
  const auto count = static_cast<std::uint32_t>(waypoints_.size());
  sample_.waypoints._maximum = count;
  sample_.waypoints._length = count;
  sample_.waypoints._buffer = waypoints_.data();
  sample_.waypoints._release = false;  // the vector, not Cyclone, frees the buffer
}

}  // namespace lf::dds
