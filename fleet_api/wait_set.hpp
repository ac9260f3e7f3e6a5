// A Cyclone DDS waitset: blocks a thread until an attached entity or condition triggers.
// WaitSet owns the waitset entity; wait() sleeps in Cyclone, it never spins.
#pragma once

#include <dds/dds.h>

#include <chrono>

#include "fleet_api/entity.hpp"

namespace lf::dds {

class WaitSet {
 public:
  explicit WaitSet(dds_entity_t participant);

  // Wakes wait() whenever `entity` triggers: a condition, or an entity's enabled statuses.
  void attach(dds_entity_t entity);

  // Blocks until an attached entity triggers or `timeout` passes; true when one triggered.
  bool wait(std::chrono::nanoseconds timeout) const;

 private:
  Entity waitset_;
};

}  // namespace lf::dds
