// One DDS domain of this process, created explicitly with its network configuration (loopback by
// default). Domain owns the domain entity: deleting it deletes every participant created in it.
#pragma once

#include <dds/dds.h>

#include "fleet_api/domain_config.hpp"
#include "fleet_api/entity.hpp"

namespace lf::dds {

class Domain {
 public:
  // Throws std::invalid_argument for a bad config, std::runtime_error when Cyclone refuses (for
  // instance when this process already has a domain with that id: share that one instead).
  explicit Domain(const DomainConfig& config);

  dds_domainid_t id() const { return id_; }

 private:
  dds_domainid_t id_;
  Entity domain_;
};

}  // namespace lf::dds
