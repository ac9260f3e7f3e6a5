// The DDS network of one deployment, read from a JSON file that every process of a LAN can share
// (docs/deployment.md): interfaces, unicast peers, multicast on or off, participant indices.
//   {"interfaces": ["lf0"], "peers": ["10.77.0.1", "10.77.0.2"], "multicast": false,
//    "participant_index": "auto", "max_participant_index": 20,
//    "security": {"directory": "certs", "identity": "agents1"}}
// Omitted fields keep NetworkConfig's loopback defaults; without "security" the domain is open.
// A secure network's files are those scripts/make_dds_certs.sh writes into its directory
// (relative to the network file): identity_ca.pem, permissions_ca.pem, governance.p7s, and the
// identity's NAME.pem, NAME.key and NAME_permissions.p7s.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fleet_api/domain_config.hpp"

namespace lf::dds {

// One line naming the file and the field: "net.json: peers[2]: '10.0.0.x/24' is not a name or
// address (letters, digits and . - _ : [ ])".
class NetworkFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `base_dir` is where a relative security directory is taken from.
NetworkConfig parse_network_config(std::string_view json_text,
                                   const std::filesystem::path& base_dir = ".");
NetworkConfig read_network_file(const std::filesystem::path& file);

// The same security with another participant's identity from the same directory; throws
// NetworkFileError when one of its files cannot be read.
SecurityFiles with_identity(const SecurityFiles& files, const std::string& identity);

// 1 to 64 of A-Z a-z 0-9 _ . -: an identity's file names are made from it.
bool is_identity_name(const std::string& name);

}  // namespace lf::dds
