#include "fleet_api/domain.hpp"

#include <string>

namespace lf::dds {

Domain::Domain(const DomainConfig& config)
    : id_(config.domain_id),
      domain_(dds_create_domain(config.domain_id, domain_config_xml(config).c_str()),
              "create domain " + std::to_string(config.domain_id) +
                  " (network: " + describe_network(config) + ")") {}

}  // namespace lf::dds
