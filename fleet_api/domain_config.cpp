#include "fleet_api/domain_config.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace lf::dds {
namespace {

// Interface names, host names and addresses (IPv4, IPv6 in brackets, ":port"): nothing that could
// break out of an XML attribute or element.
bool plain_network_name(const std::string& text) {
  if (text.empty() || text.size() > 253) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '_' ||
           c == ':' || c == '[' || c == ']';
  });
}

void validate_names(const std::vector<std::string>& names, const std::string& field,
                    bool may_be_empty) {
  if (names.empty() && !may_be_empty) {
    throw std::invalid_argument("DomainConfig.network." + field + ": at least one is needed");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!plain_network_name(names[i])) {
      throw std::invalid_argument("DomainConfig.network." + field + "[" + std::to_string(i) +
                                  "]: '" + names[i].substr(0, 40) +
                                  "' is not a name or address (letters, digits and . - _ : [ ])");
    }
  }
}

void validate_network(const NetworkConfig& network) {
  if (network.max_participant_index < 0 ||
      network.max_participant_index > kMaxParticipantIndexLimit) {
    throw std::invalid_argument("DomainConfig.network.max_participant_index: " +
                                std::to_string(network.max_participant_index) + " is outside 0.." +
                                std::to_string(kMaxParticipantIndexLimit));
  }
  if (network.participant_index && (*network.participant_index < 0 ||
                                    *network.participant_index > network.max_participant_index)) {
    throw std::invalid_argument(
        "DomainConfig.network.participant_index: " + std::to_string(*network.participant_index) +
        " is outside 0.." + std::to_string(network.max_participant_index) +
        " (max_participant_index)");
  }
  validate_names(network.interfaces, "interfaces", false);
  // Without peers and without multicast a participant would never find another one.
  validate_names(network.peers, "peers", network.multicast);
}

std::string joined_head(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string text = names.front();
  if (names.size() > 1) text += " (+" + std::to_string(names.size() - 1) + ")";
  return text;
}

}  // namespace

void validate(const DomainConfig& config) {
  if (config.domain_id > kMaxDomainId) {
    throw std::invalid_argument("DomainConfig.domain_id: " + std::to_string(config.domain_id) +
                                " is above " + std::to_string(kMaxDomainId));
  }
  if (config.cyclone_uri.empty()) validate_network(config.network);
}

std::string domain_config_xml(const DomainConfig& config) {
  validate(config);
  if (!config.cyclone_uri.empty()) return config.cyclone_uri;
  const NetworkConfig& network = config.network;
  std::string xml = "<CycloneDDS><Domain id=\"any\"><General><Interfaces>";
  for (const std::string& name : network.interfaces) {
    xml += "<NetworkInterface " + std::string(std::isdigit(name.front()) ? "address" : "name") +
           "=\"" + name + "\"/>";
  }
  xml += "</Interfaces><AllowMulticast>" + std::string(network.multicast ? "true" : "false") +
         "</AllowMulticast></General><Discovery><ParticipantIndex>" +
         (network.participant_index ? std::to_string(*network.participant_index) : "auto") +
         "</ParticipantIndex><MaxAutoParticipantIndex>" +
         std::to_string(network.max_participant_index) + "</MaxAutoParticipantIndex><Peers>";
  for (const std::string& peer : network.peers) xml += "<Peer address=\"" + peer + "\"/>";
  return xml + "</Peers></Discovery></Domain></CycloneDDS>";
}

std::string describe_network(const DomainConfig& config) {
  if (!config.cyclone_uri.empty()) return "CYCLONEDDS_URI";
  const NetworkConfig& network = config.network;
  const NetworkConfig loopback;
  if (network.interfaces == loopback.interfaces && network.peers == loopback.peers &&
      !network.multicast) {
    return "loopback";
  }
  return "interfaces " + joined_head(network.interfaces) + ", peers " + joined_head(network.peers) +
         ", multicast " + (network.multicast ? "on" : "off");
}

}  // namespace lf::dds
