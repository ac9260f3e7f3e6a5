// The DDS network of one deployment, read from a JSON file that every process of a LAN can share
// (docs/deployment.md): interfaces, unicast peers, multicast on or off, participant indices.
//   {"interfaces": ["lf0"], "peers": ["10.77.0.1", "10.77.0.2"], "multicast": false,
//    "participant_index": "auto", "max_participant_index": 20}
// Omitted fields keep NetworkConfig's loopback defaults.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "fleet_api/domain_config.hpp"

namespace lf::dds {

// One line naming the file and the field: "net.json: peers[2]: '10.0.0.x/24' is not a name or
// address (letters, digits and . - _ : [ ])".
class NetworkFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

NetworkConfig parse_network_config(std::string_view json_text);
NetworkConfig read_network_file(const std::filesystem::path& file);

}  // namespace lf::dds
