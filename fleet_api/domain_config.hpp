// Settings of a DDS domain on this machine: loopback only, unicast discovery, no multicast.
// DomainConfig and loopback_config_xml(), the Cyclone DDS XML that dds_create_domain takes.
#pragma once

#include <dds/dds.h>

#include <string>

namespace lf::dds {

// Highest domain id whose ports (7400 + 250 * id + ...) still fit below 65536.
inline constexpr dds_domainid_t kMaxDomainId = 232;
// Participant indices past this collide with the next domain's ports.
inline constexpr int kMaxParticipantIndexLimit = 119;

struct DomainConfig {
  // Processes (or tests) on different domain ids never see each other's samples.
  dds_domainid_t domain_id = 0;
  // Discovery probes participant indices 0..max_participant_index on 127.0.0.1, so at most
  // max_participant_index + 1 participants fit per host and domain.
  int max_participant_index = 20;
};

// Throws std::invalid_argument naming the field when the domain id or index is out of range.
void validate(const DomainConfig& config);

// <CycloneDDS><Domain id="any">: interface "lo", multicast off, unicast peer 127.0.0.1 with
// automatic participant indices up to config.max_participant_index.
std::string loopback_config_xml(const DomainConfig& config);

}  // namespace lf::dds
