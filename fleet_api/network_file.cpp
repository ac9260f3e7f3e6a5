#include "fleet_api/network_file.hpp"

#include <string>
#include <vector>

#include "base/json_fields.hpp"
#include "base/text_file.hpp"

namespace lf::dds {
namespace {

namespace fields = base::fields;
using fields::json;

// At most this many interfaces or peers: a LAN deployment lists its hosts, not a subnet.
constexpr std::size_t kMaxNames = 256;

std::vector<std::string> name_list(const json& value, const std::string& where) {
  const json& array = fields::require_array(value, where);
  if (array.size() > kMaxNames) {
    fields::fail(where, "at most " + std::to_string(kMaxNames) + " entries, got " +
                            std::to_string(array.size()));
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < array.size(); ++i) {
    names.push_back(fields::non_empty_string(array[i], fields::element(where, i)));
  }
  return names;
}

NetworkConfig network_of(const json& document) {
  fields::require_known_fields(document, "",
                               {"interfaces", "peers", "multicast", "participant_index",
                                "max_participant_index"});
  NetworkConfig network;
  if (const json* value = fields::optional(document, "interfaces")) {
    network.interfaces = name_list(*value, "interfaces");
  }
  if (const json* value = fields::optional(document, "peers")) {
    network.peers = name_list(*value, "peers");
  }
  if (const json* value = fields::optional(document, "multicast")) {
    if (!value->is_boolean()) {
      fields::fail("multicast", "expected true or false, got " + fields::describe(*value));
    }
    network.multicast = value->get<bool>();
  }
  if (const json* value = fields::optional(document, "max_participant_index")) {
    network.max_participant_index = static_cast<int>(fields::integer_in_range(
        *value, "max_participant_index", 0, kMaxParticipantIndexLimit));
  }
  if (const json* value = fields::optional(document, "participant_index")) {
    if (!(value->is_string() && value->get<std::string>() == "auto")) {
      network.participant_index = static_cast<int>(fields::integer_in_range(
          *value, "participant_index", 0, network.max_participant_index));
    }
  }
  try {
    validate(DomainConfig{.network = network});
  } catch (const std::invalid_argument& error) {
    // "DomainConfig.network.peers[2]: ..." names the field as the file does.
    std::string line = error.what();
    const std::string prefix = "DomainConfig.network.";
    throw fields::FieldError("", line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : line);
  }
  return network;
}

}  // namespace

NetworkConfig parse_network_config(std::string_view json_text) {
  try {
    return network_of(fields::parse_json_text(json_text));
  } catch (const fields::FieldError& error) {
    throw NetworkFileError(error.what());
  }
}

NetworkConfig read_network_file(const std::filesystem::path& file) {
  std::string text;
  try {
    text = base::read_text_file(file, file.string());
  } catch (const base::FileReadError& error) {
    throw NetworkFileError(error.what());
  }
  try {
    return network_of(fields::parse_json_text(text));
  } catch (const fields::FieldError& error) {
    throw NetworkFileError(file.string() + ": " + error.what());
  }
}

}  // namespace lf::dds
