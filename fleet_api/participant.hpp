// A DDS domain participant, the parent of every topic, writer and reader of this wrapper.
// Participant owns its participant entity and shares ownership of the domain it lives in.
#pragma once

#include <dds/dds.h>

#include <memory>

#include "fleet_api/domain.hpp"
#include "fleet_api/entity.hpp"

namespace lf::dds {

class Participant {
 public:
  // Creates the domain (one per process and domain id) and a participant in it.
  explicit Participant(const DomainConfig& config);
  // A further participant in a domain this process already has, e.g. `Participant(first.domain())`.
  explicit Participant(std::shared_ptr<const Domain> domain);

  dds_entity_t get() const { return participant_.get(); }
  const std::shared_ptr<const Domain>& domain() const { return domain_; }

 private:
  std::shared_ptr<const Domain> domain_;  // declared first: outlives the participant
  Entity participant_;
};

}  // namespace lf::dds
