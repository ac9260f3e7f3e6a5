#include "fleet_api/domain_config.hpp"

#include <stdexcept>

namespace lf::dds {

void validate(const DomainConfig& config) {
  if (config.domain_id > kMaxDomainId) {
    throw std::invalid_argument("DomainConfig.domain_id: " + std::to_string(config.domain_id) +
                                " is above " + std::to_string(kMaxDomainId));
  }
  if (config.max_participant_index < 0 ||
      config.max_participant_index > kMaxParticipantIndexLimit) {
    throw std::invalid_argument(
        "DomainConfig.max_participant_index: " + std::to_string(config.max_participant_index) +
        " is outside 0.." + std::to_string(kMaxParticipantIndexLimit));
  }
}

std::string loopback_config_xml(const DomainConfig& config) {
  validate(config);
  return "<CycloneDDS><Domain id=\"any\">"
         "<General>"
         "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast>"
         "</General>"
         "<Discovery>"
         "<ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>" +
         std::to_string(config.max_participant_index) +
         "</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers>"
         "</Discovery>"
         "</Domain></CycloneDDS>";
}

}  // namespace lf::dds
