#include "fleet_api/domain_flags.hpp"

#include <cstdlib>
#include <memory>

#include "fleet_api/network_file.hpp"

namespace lf::dds {
namespace {

// Which of the two flags that both set the participant index limit came first.
struct GivenFlags {
  bool network_file = false;
  bool max_participant_index = false;
};

constexpr const char* kBothGiven =
    "give either --dds-network or --max-participant-index (the file's max_participant_index)";

}  // namespace

std::string cyclone_uri_from_environment() {
  const char* value = std::getenv("CYCLONEDDS_URI");
  return value == nullptr ? std::string() : std::string(value);
}

void add_domain_flags(base::CommandLine& cli, DomainConfig& config) {
  config.cyclone_uri = cyclone_uri_from_environment();
  auto given = std::make_shared<GivenFlags>();
  cli.value("--domain", [&config](const base::FlagValue& v) {
    config.domain_id = static_cast<dds_domainid_t>(v.integer(0, kMaxDomainId));
  });
  cli.value("--max-participant-index", [&config, given](const base::FlagValue& v) {
    if (given->network_file) v.fail(kBothGiven);
    given->max_participant_index = true;
    config.network.max_participant_index =
        static_cast<int>(v.integer(0, kMaxParticipantIndexLimit));
  });
  cli.value("--dds-network", [&config, given](const base::FlagValue& v) {
    if (given->max_participant_index) v.fail(kBothGiven);
    given->network_file = true;
    try {
      config.network = read_network_file(v.text);
    } catch (const NetworkFileError& error) {
      v.fail(error.what());
    }
    config.cyclone_uri.clear();
  });
}

}  // namespace lf::dds
