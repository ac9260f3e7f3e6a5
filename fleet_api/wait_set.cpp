#include "fleet_api/wait_set.hpp"

#include <algorithm>

#include "fleet_api/dds_error.hpp"

namespace lf::dds {

WaitSet::WaitSet(dds_entity_t participant)
    : waitset_(dds_create_waitset(participant), "create waitset") {}

void WaitSet::attach(dds_entity_t entity) {
  check(dds_waitset_attach(waitset_.get(), entity, entity), "attach to waitset");
}

bool WaitSet::wait(std::chrono::nanoseconds timeout) const {
  const dds_duration_t relative = std::max<dds_duration_t>(timeout.count(), 0);
  const dds_return_t triggered = dds_waitset_wait(waitset_.get(), nullptr, 0, relative);
  check(triggered, "wait on waitset");
  return triggered > 0;
}

}  // namespace lf::dds
