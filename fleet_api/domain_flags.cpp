#include "fleet_api/domain_flags.hpp"

#include <cstdlib>
#include <memory>
#include <optional>

#include "fleet_api/network_file.hpp"

namespace lf::dds {
namespace {

// What the flags said, resolved once every argument is read, so that their order does not matter.
struct GivenFlags {
  std::optional<std::string> network_file;
  std::optional<int> max_participant_index;
  std::optional<std::string> identity;
};

void resolve(const GivenFlags& given, DomainConfig& config) {
  if (given.network_file) {
    try {
      config.network = read_network_file(*given.network_file);
    } catch (const NetworkFileError& error) {
      throw base::UsageError(std::string("--dds-network: ") + error.what());
    }
    config.cyclone_uri.clear();
  } else {
    config.cyclone_uri = cyclone_uri_from_environment();
  }
  if (given.max_participant_index) {
    if (given.network_file) {
      throw base::UsageError(
          "--max-participant-index: give it in the --dds-network file (max_participant_index)");
    }
    config.network.max_participant_index = *given.max_participant_index;
  }
  if (given.identity) {
    if (!config.network.security) {
      throw base::UsageError(
          "--dds-identity: the DDS network is not secure (no \"security\" in a --dds-network "
          "file)");
    }
    try {
      config.network.security = with_identity(*config.network.security, *given.identity);
    } catch (const NetworkFileError& error) {
      throw base::UsageError(std::string("--dds-identity: ") + error.what());
    }
  }
}

}  // namespace

std::string cyclone_uri_from_environment() {
  const char* value = std::getenv("CYCLONEDDS_URI");
  return value == nullptr ? std::string() : std::string(value);
}

void add_domain_flags(base::CommandLine& cli, DomainConfig& config) {
  auto given = std::make_shared<GivenFlags>();
  cli.value("--domain", [&config](const base::FlagValue& v) {
    config.domain_id = static_cast<dds_domainid_t>(v.integer(0, kMaxDomainId));
  });
  cli.value("--max-participant-index", [given](const base::FlagValue& v) {
    given->max_participant_index = static_cast<int>(v.integer(0, kMaxParticipantIndexLimit));
  });
  cli.value("--dds-network", [given](const base::FlagValue& v) { given->network_file = v.text; });
  cli.value("--dds-identity", [given](const base::FlagValue& v) {
    if (!is_identity_name(v.text))
      v.fail("expected 1 to 64 of A-Z a-z 0-9 _ . -, got '" + v.text + "'");
    given->identity = v.text;
  });
  cli.after_parse([given, &config] { resolve(*given, config); });
}

}  // namespace lf::dds
