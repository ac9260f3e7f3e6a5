#include "fleet_api/network_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <system_error>
#include <utility>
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

namespace fs = std::filesystem;

// FieldError at `where` unless `path` is a readable file.
void require_readable(const fs::path& path, const std::string& where) {
  std::error_code error;
  if (!fs::is_regular_file(path, error) || ::access(path.c_str(), R_OK) != 0) {
    fields::fail(where, "cannot read '" + path.string() + "'");
  }
}

SecurityFiles files_in(const fs::path& directory, const std::string& identity,
                       const std::string& where) {
  const fs::path dir = fs::absolute(directory).lexically_normal();
  SecurityFiles files;
  const std::pair<std::string*, std::string> named[] = {
      {&files.identity_ca, "identity_ca.pem"}, {&files.permissions_ca, "permissions_ca.pem"},
      {&files.governance, "governance.p7s"},   {&files.certificate, identity + ".pem"},
      {&files.private_key, identity + ".key"}, {&files.permissions, identity + "_permissions.p7s"}};
  for (const auto& [field, name] : named) {
    require_readable(dir / name, where);
    *field = (dir / name).string();
  }
  return files;
}

SecurityFiles security_of(const json& value, const fs::path& base_dir) {
  fields::require_known_fields(value, "security", {"directory", "identity", "plugin_directory"});
  const std::string directory = fields::non_empty_string(
      fields::required(value, "directory", "security"), "security.directory");
  const std::string identity = fields::non_empty_string(
      fields::required(value, "identity", "security"), "security.identity");
  if (!is_identity_name(identity)) {
    fields::fail("security.identity",
                 "expected 1 to 64 of A-Z a-z 0-9 _ . -, got " + fields::quoted(identity));
  }
  const fs::path dir =
      fs::path(directory).is_absolute() ? fs::path(directory) : base_dir / directory;
  SecurityFiles files = files_in(dir, identity, "security");
  if (const json* plugins = fields::optional(value, "plugin_directory")) {
    files.plugin_directory = fields::non_empty_string(*plugins, "security.plugin_directory");
  }
  return files;
}

NetworkConfig network_of(const json& document, const fs::path& base_dir) {
  fields::require_known_fields(document, "",
                               {"interfaces", "peers", "multicast", "participant_index",
                                "max_participant_index", "security"});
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
    network.max_participant_index = static_cast<int>(
        fields::integer_in_range(*value, "max_participant_index", 0, kMaxParticipantIndexLimit));
  }
  if (const json* value = fields::optional(document, "participant_index")) {
    if (!(value->is_string() && value->get<std::string>() == "auto")) {
      network.participant_index = static_cast<int>(
          fields::integer_in_range(*value, "participant_index", 0, network.max_participant_index));
    }
  }
  if (const json* value = fields::optional(document, "security")) {
    network.security = security_of(*value, base_dir);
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

bool is_identity_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
  });
}

SecurityFiles with_identity(const SecurityFiles& files, const std::string& identity) {
  try {
    SecurityFiles other = files_in(fs::path(files.certificate).parent_path(), identity, identity);
    other.plugin_directory = files.plugin_directory;
    return other;
  } catch (const fields::FieldError& error) {
    throw NetworkFileError(error.what());
  }
}

NetworkConfig parse_network_config(std::string_view json_text, const fs::path& base_dir) {
  try {
    return network_of(fields::parse_json_text(json_text), base_dir);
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
    return network_of(fields::parse_json_text(text), file.parent_path());
  } catch (const fields::FieldError& error) {
    throw NetworkFileError(file.string() + ": " + error.what());
  }
}

}  // namespace lf::dds
