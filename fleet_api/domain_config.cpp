#include "fleet_api/domain_config.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <utility>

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

// File paths go into the XML as file: URIs: nothing that could end the element.
void validate_security(const SecurityFiles& files) {
  const std::pair<const char*, const std::string*> named[] = {
      {"identity_ca", &files.identity_ca},
      {"certificate", &files.certificate},
      {"private_key", &files.private_key},
      {"permissions_ca", &files.permissions_ca},
      {"governance", &files.governance},
      {"permissions", &files.permissions},
      {"plugin_directory", &files.plugin_directory}};
  for (const auto& [name, path] : named) {
    if (path->empty() || path->find_first_of("<>&\"'") != std::string::npos) {
      throw std::invalid_argument(std::string("DomainConfig.network.security.") + name + ": '" +
                                  path->substr(0, 60) +
                                  "' is not a file path (empty, or with < > & \" ')");
    }
  }
}

std::string security_xml(const SecurityFiles& files) {
  const auto library = [&](const char* name, const char* init, const char* finalize) {
    return "<Library path=\"" + files.plugin_directory + "/lib" + name + ".so\" initFunction=\"" +
           init + "\" finalizeFunction=\"" + finalize + "\"/>";
  };
  return "<Security><Authentication>" +
         library("dds_security_auth", "init_authentication", "finalize_authentication") +
         "<IdentityCA>file:" + files.identity_ca +
         "</IdentityCA><IdentityCertificate>file:" + files.certificate +
         "</IdentityCertificate><PrivateKey>file:" + files.private_key +
         "</PrivateKey></Authentication><AccessControl>" +
         library("dds_security_ac", "init_access_control", "finalize_access_control") +
         "<PermissionsCA>file:" + files.permissions_ca +
         "</PermissionsCA><Governance>file:" + files.governance +
         "</Governance><Permissions>file:" + files.permissions +
         "</Permissions></AccessControl><Cryptographic>" +
         library("dds_security_crypto", "init_crypto", "finalize_crypto") +
         "</Cryptographic></Security>";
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
  if (network.security) validate_security(*network.security);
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
  // Cyclone merges the configurations of a comma-separated list, later ones over earlier ones.
  const std::string batching =
      "<CycloneDDS><Domain id=\"any\"><Internal><WriteBatch>true</WriteBatch></Internal></Domain>"
      "</CycloneDDS>";
  if (!config.cyclone_uri.empty())
    return config.write_batching ? config.cyclone_uri + "," + batching : config.cyclone_uri;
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
  xml += "</Peers></Discovery>";
  if (config.write_batching) xml += "<Internal><WriteBatch>true</WriteBatch></Internal>";
  if (network.security) xml += security_xml(*network.security);
  return xml + "</Domain></CycloneDDS>";
}

std::string describe_network(const DomainConfig& config) {
  if (!config.cyclone_uri.empty()) return "CYCLONEDDS_URI";
  const NetworkConfig& network = config.network;
  const NetworkConfig loopback;
  if (network.interfaces == loopback.interfaces && network.peers == loopback.peers &&
      !network.multicast && !network.security) {
    return "loopback";
  }
  return "interfaces " + joined_head(network.interfaces) + ", peers " + joined_head(network.peers) +
         ", multicast " + (network.multicast ? "on" : "off") +
         (network.security ? ", secure as " + network.security->certificate : "");
}

}  // namespace lf::dds
