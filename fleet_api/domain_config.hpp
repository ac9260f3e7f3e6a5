// Settings of a DDS domain: its id and the network it runs on. The default is loopback only
// (interface "lo", unicast discovery of 127.0.0.1, no multicast); a NetworkConfig names other
// interfaces and peers for a fleet spread over hosts (docs/deployment.md). domain_config_xml()
// gives the Cyclone DDS configuration that dds_create_domain takes.
#pragma once

#include <dds/dds.h>

#include <optional>
#include <string>
#include <vector>

namespace lf::dds {

// Highest domain id whose ports (7400 + 250 * id + ...) still fit below 65536.
inline constexpr dds_domainid_t kMaxDomainId = 232;
// Participant indices past this collide with the next domain's ports.
inline constexpr int kMaxParticipantIndexLimit = 119;

// Where a participant's traffic goes. Cyclone DDS discovers other participants by sending to
// every peer the ports of participant indices 0..max_participant_index (unicast), and by multicast
// when that is on.
// DDS Security (the OMG specification's builtin plugins, which Debian's Cyclone DDS ships): the
// participant's identity and permissions, as scripts/make_dds_certs.sh lays them out.
struct SecurityFiles {
  std::string identity_ca;     // PEM: the CA that signed every participant's certificate
  std::string certificate;     // PEM: this participant's identity
  std::string private_key;     // PEM: its key
  std::string permissions_ca;  // PEM: the CA that signed the governance and permissions
  std::string governance;      // S/MIME-signed XML: how the domain is protected
  std::string permissions;     // S/MIME-signed XML: what this participant may publish and read
  std::string plugin_directory = "/usr/lib/x86_64-linux-gnu/libddsc0debian";
};

struct NetworkConfig {
  // Network interfaces, by name ("eth0") or address ("10.0.0.5"); Cyclone uses each of them.
  std::vector<std::string> interfaces{"lo"};
  // Hosts to discover participants on, by address or name, optionally ":port".
  std::vector<std::string> peers{"127.0.0.1"};
  bool multicast = false;
  // Empty: the first free index ("auto"). A fixed index must be at most max_participant_index.
  std::optional<int> participant_index{};
  // The highest index "auto" takes; discovery probes the indices' ports on every peer. With "auto",
  // max_participant_index participants fit per host and domain (bench/results/hosts.md).
  int max_participant_index = 20;
  // Set: the domain is secure; a participant without a valid certificate and permissions can
  // neither read nor write its topics.
  std::optional<SecurityFiles> security{};
};

struct DomainConfig {
  // Processes (or tests) on different domain ids never see each other's samples.
  dds_domainid_t domain_id = 0;
  NetworkConfig network{};
  // Non-empty: a Cyclone DDS configuration as CYCLONEDDS_URI holds it (XML, or file:// URIs, comma
  // separated), used instead of `network`.
  std::string cyclone_uri{};
  // Cyclone's Internal/WriteBatch, for a process that writes many small samples per tick (lf-sim's
  // poses of the whole fleet, lf-agent's commands and states of its robots): its writers keep what
  // they write until Writer::flush (or a full packet), so that one tick's samples to one host go
  // in a few packets rather than one each. Every writer of such a process flushes once per tick.
  bool write_batching = false;
};

// Throws std::invalid_argument naming the field when the domain id, an index, an interface or a
// peer is out of range or not a plain name or address.
void validate(const DomainConfig& config);

// The configuration string for dds_create_domain: `cyclone_uri` when set, else
// <CycloneDDS><Domain id="any"> with the interfaces, multicast, the peers and the participant
// index of `network`. Validates first.
std::string domain_config_xml(const DomainConfig& config);

// One line for a tool's start-up message: "loopback", "interfaces lf0, peers 10.77.0.1 (+3),
// multicast off" or "CYCLONEDDS_URI".
std::string describe_network(const DomainConfig& config);

}  // namespace lf::dds
