// The DDS flags every LF process that joins the fleet's domain takes, in one place: --domain,
// --dds-network FILE (fleet_api/network_file.hpp), --dds-identity NAME (a secure network's
// participant, its files named as scripts/make_dds_certs.sh names them) and
// --max-participant-index. Without --dds-network, a set CYCLONEDDS_URI is the network; without
// either, loopback.
#pragma once

#include <string>

#include "base/command_line.hpp"
#include "fleet_api/domain_config.hpp"

namespace lf::dds {

// Registers the flags on `cli`; once every argument is read they set `config`: the network from
// the file, else config.cyclone_uri from CYCLONEDDS_URI. A bad file, --max-participant-index with
// --dds-network (the file says it), or --dds-identity without a secure network is a
// base::UsageError naming the flag.
void add_domain_flags(base::CommandLine& cli, DomainConfig& config);

// The value of CYCLONEDDS_URI, empty when it is not set.
std::string cyclone_uri_from_environment();

}  // namespace lf::dds
