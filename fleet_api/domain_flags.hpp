// The DDS flags every LF process that joins the fleet's domain takes, in one place: --domain,
// --dds-network FILE (fleet_api/network_file.hpp) and --max-participant-index. Without
// --dds-network, a set CYCLONEDDS_URI is the network; without either, loopback.
#pragma once

#include <string>

#include "base/command_line.hpp"
#include "fleet_api/domain_config.hpp"

namespace lf::dds {

inline constexpr const char* kDomainFlagsUsage =
    "[--domain N] [--dds-network FILE] [--max-participant-index N]";

// Registers the flags on `cli`, writing into `config`, and sets config.cyclone_uri from
// CYCLONEDDS_URI now (--dds-network clears it again). A bad file, or --max-participant-index
// together with --dds-network (the file says it), is a base::UsageError naming the flag.
void add_domain_flags(base::CommandLine& cli, DomainConfig& config);

// The value of CYCLONEDDS_URI, empty when it is not set.
std::string cyclone_uri_from_environment();

}  // namespace lf::dds
